<?xml version="1.0" ?>
<!--
  duet's bachata rules: every move may follow every other; each leader move is danced with its
  partner move. The music: Tempo="110-150" Meter="4/4".
-->
<DanceRules Tempo="110-150" Meter="4/4">
<MoveGraph Nodes="4">
<Move Type="SideBasic" Active="True" IK="On" Edges="4" Matches="1">
<Edges><Edge Type="SideBasic" /><Edge Type="Box" /><Edge Type="Turn" /><Edge Type="UnderarmTurn" /></Edges>
<Matches><Match Type="SideBasic_P" /></Matches>
</Move>
<Move Type="Box" Active="True" IK="On" Edges="4" Matches="1">
<Edges><Edge Type="SideBasic" /><Edge Type="Box" /><Edge Type="Turn" /><Edge Type="UnderarmTurn" /></Edges>
<Matches><Match Type="Box_P" /></Matches>
</Move>
<Move Type="Turn" Active="True" IK="On" Edges="4" Matches="1">
<Edges><Edge Type="SideBasic" /><Edge Type="Box" /><Edge Type="Turn" /><Edge Type="UnderarmTurn" /></Edges>
<Matches><Match Type="Turn_P" /></Matches>
</Move>
<Move Type="UnderarmTurn" Active="True" IK="On" Edges="4" Matches="1">
<Edges><Edge Type="SideBasic" /><Edge Type="Box" /><Edge Type="Turn" /><Edge Type="UnderarmTurn" /></Edges>
<Matches><Match Type="UnderarmTurn_P" /></Matches>
</Move>
</MoveGraph>
<Combinations>
<Category Type="Intro" Total="1">
<Combo Name="Settle" Moves="1"><Move Type="SideBasic" Times="2" /></Combo>
</Category>
<Category Type="Beginning" Total="2">
<Combo Name="Open" Moves="2"><Move Type="SideBasic" Times="1" /><Move Type="Box" Times="1" /></Combo>
<Combo Name="Open2" Moves="2"><Move Type="SideBasic" Times="1" /><Move Type="Turn" Times="1" /></Combo>
</Category>
<Category Type="Middle" Total="2">
<Combo Name="Show" Moves="2"><Move Type="Box" Times="1" /><Move Type="Turn" Times="1" /></Combo>
<Combo Name="Show2" Moves="2"><Move Type="Turn" Times="1" /><Move Type="UnderarmTurn" Times="1" /></Combo>
</Category>
<Category Type="Ending" Total="1">
<Combo Name="Close" Moves="1"><Move Type="SideBasic" Times="1" /></Combo>
</Category>
</Combinations>
</DanceRules>
