<?xml version="1.0" ?>
<!--
  duet's cha-cha rules: every move may follow every other; each leader move is danced with its
  partner move. The music: Tempo="100-140" Meter="4/4".
-->
<DanceRules Tempo="100-140" Meter="4/4">
<MoveGraph Nodes="4">
<Move Type="Basic" Active="True" IK="On" Edges="4" Matches="1">
<Edges><Edge Type="Basic" /><Edge Type="NewYork" /><Edge Type="HandToHand" /><Edge Type="SpotTurn" /></Edges>
<Matches><Match Type="Basic_P" /></Matches>
</Move>
<Move Type="NewYork" Active="True" IK="On" Edges="4" Matches="1">
<Edges><Edge Type="Basic" /><Edge Type="NewYork" /><Edge Type="HandToHand" /><Edge Type="SpotTurn" /></Edges>
<Matches><Match Type="NewYork_P" /></Matches>
</Move>
<Move Type="HandToHand" Active="True" IK="On" Edges="4" Matches="1">
<Edges><Edge Type="Basic" /><Edge Type="NewYork" /><Edge Type="HandToHand" /><Edge Type="SpotTurn" /></Edges>
<Matches><Match Type="HandToHand_P" /></Matches>
</Move>
<Move Type="SpotTurn" Active="True" IK="On" Edges="4" Matches="1">
<Edges><Edge Type="Basic" /><Edge Type="NewYork" /><Edge Type="HandToHand" /><Edge Type="SpotTurn" /></Edges>
<Matches><Match Type="SpotTurn_P" /></Matches>
</Move>
</MoveGraph>
<Combinations>
<Category Type="Intro" Total="1">
<Combo Name="Settle" Moves="1"><Move Type="Basic" Times="2" /></Combo>
</Category>
<Category Type="Beginning" Total="2">
<Combo Name="Open" Moves="2"><Move Type="Basic" Times="1" /><Move Type="NewYork" Times="1" /></Combo>
<Combo Name="Open2" Moves="2"><Move Type="Basic" Times="1" /><Move Type="HandToHand" Times="1" /></Combo>
</Category>
<Category Type="Middle" Total="2">
<Combo Name="Show" Moves="2"><Move Type="NewYork" Times="1" /><Move Type="SpotTurn" Times="1" /></Combo>
<Combo Name="Show2" Moves="2"><Move Type="HandToHand" Times="1" /><Move Type="SpotTurn" Times="1" /></Combo>
</Category>
<Category Type="Ending" Total="1">
<Combo Name="Close" Moves="1"><Move Type="Basic" Times="1" /></Combo>
</Category>
</Combinations>
</DanceRules>
