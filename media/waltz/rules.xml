<?xml version="1.0" ?>
<!--
  duet's waltz rules: a 3/4 dance written for duet (not from the thesis), in the thesis' format.
  Moves of 6 beats (the boxes) and 3 beats (the hesitations) mix, and there are three time
  groups, not salsa's four. UnderarmTurn is defined but not Active: generation never uses it.
-->
<DanceRules Tempo="130-200" Meter="3/4">
<MoveGraph Nodes="5">
<Move Type="Box" Active="True" IK="On" Edges="3" Matches="1">
<Edges>
<Edge Type="Box" />
<Edge Type="LeftBoxTurn" />
<Edge Type="ForwardHesitation" />
</Edges>
<Matches>
<Match Type="Box_P" />
</Matches>
</Move>
<Move Type="LeftBoxTurn" Active="True" IK="On" Edges="2" Matches="1">
<Edges>
<Edge Type="LeftBoxTurn" />
<Edge Type="Box" />
</Edges>
<Matches>
<Match Type="LeftBoxTurn_P" />
</Matches>
</Move>
<Move Type="ForwardHesitation" Active="True" IK="On" Edges="1" Matches="1">
<Edges>
<Edge Type="BackHesitation" />
</Edges>
<Matches>
<Match Type="ForwardHesitation_P" />
</Matches>
</Move>
<Move Type="BackHesitation" Active="True" IK="On" Edges="2" Matches="1">
<Edges>
<Edge Type="Box" />
<Edge Type="ForwardHesitation" />
</Edges>
<Matches>
<Match Type="BackHesitation_P" />
</Matches>
</Move>
<Move Type="UnderarmTurn" Active="False" IK="On" Edges="1" Matches="1">
<Edges>
<Edge Type="Box" />
</Edges>
<Matches>
<Match Type="UnderarmTurn_P" />
</Matches>
</Move>
</MoveGraph>
<Combinations>
<Category Type="Intro" Total="1">
<Combo Name="Opening" Moves="1">
<Move Type="Box" Times="2" />
</Combo>
</Category>
<Category Type="Middle" Total="2">
<Combo Name="TurningBox" Moves="3">
<Move Type="Box" Times="1" />
<Move Type="LeftBoxTurn" Times="4" />
<Move Type="Box" Times="1" />
</Combo>
<Combo Name="Hesitations" Moves="3">
<Move Type="ForwardHesitation" Times="1" />
<Move Type="BackHesitation" Times="1" />
<Move Type="Box" Times="1" />
</Combo>
</Category>
<Category Type="Ending" Total="1">
<Combo Name="Closing" Moves="3">
<Move Type="LeftBoxTurn" Times="2" />
<Move Type="Box" Times="1" />
<Move Type="ForwardHesitation" Times="1" />
</Combo>
</Category>
</Combinations>
</DanceRules>
