<?xml version="1.0" ?>
<!--
  duet's salsa rules: the thesis' appendix 9 rules file (../shared/fixtures/seed/rules.xml)
  with its slips fixed. Every change:
  1. Intro combo "Standard": <Move Type="RightTurn"> -> "TurnRight". No move is called
     RightTurn; the graph, the moves file and the other combos all call it TurnRight.
  2. Intro combo "Standard": Moves="5" -> "4". It lists four moves (Mambo x2, TurnRight,
     Cumbia, Mambo).
  3. Ending combo "Standard_Ending": Moves="4" -> "3". It lists three moves.
  4. TurnRight: added <Edge Type="Cumbia" /> (Edges="1" -> "2"). The Intro and Middle combos
     both dance TurnRight then Cumbia, a transition the graph did not have.
  Nothing else differs: names, order, sizes and the other counts are the appendix's.
-->
<DanceRules Tempo="150-220" Meter="4/4">
<MoveGraph Nodes="6">
<Move Type="Mambo" Active="True" IK="On" Edges="6" Matches="1">
<Edges>
<Edge Type="Mambo" />
<Edge Type="Rumba" />
<Edge Type="Cumbia" />
<Edge Type="Diagonal" />
<Edge Type="Pasito" />
<Edge Type="TurnRight" />
</Edges>
<Matches>
<Match Type="Mambo_P" />
</Matches>
</Move>
<Move Type="Rumba" Active="True" IK="On" Edges="3" Matches="1">
<Edges>
<Edge Type="Mambo" />
<Edge Type="Rumba" />
<Edge Type="Cumbia" />
</Edges>
<Matches>
<Match Type="Rumba_P" />
</Matches>
</Move>
<Move Type="Cumbia" Active="True" IK="On" Edges="3" Matches="1">
<Edges>
<Edge Type="Mambo" />
<Edge Type="Rumba" />
<Edge Type="Cumbia" />
</Edges>
<Matches>
<Match Type="Cumbia_P" />
</Matches>
</Move>
<Move Type="Diagonal" Active="True" IK="On" Edges="1" Matches="1">
<Edges>
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="Diagonal_P" />
</Matches>
</Move>
<Move Type="Pasito" Active="True" IK="On" Edges="1" Matches="1">
<Edges>
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="Pasito_P" />
</Matches>
</Move>
<Move Type="TurnRight" Active="True" IK="On" Edges="2" Matches="2">
<Edges>
<Edge Type="Mambo" />
<Edge Type="Cumbia" />
</Edges>
<Matches>
<Match Type="Mambo_P" />
<Match Type="TurnRight_P" />
</Matches>
</Move>
</MoveGraph>
<Combinations>
<Category Type="Intro" Total="1">
<Combo Name="Standard" Moves="4">
<Move Type="Mambo" Times="2" />
<Move Type="TurnRight" Times="1" />
<Move Type="Cumbia" Times="1" />
<Move Type="Mambo" Times="1" />
</Combo>
</Category>
<Category Type="Beginning" Total="1">
<Combo Name="Standard" Moves="4">
<Move Type="Mambo" Times="1" />
<Move Type="Rumba" Times="1" />
<Move Type="Mambo" Times="1" />
<Move Type="Cumbia" Times="1" />
</Combo>
</Category>
<Category Type="Middle" Total="1">
<Combo Name="Standard" Moves="4">
<Move Type="Mambo" Times="1" />
<Move Type="TurnRight" Times="1" />
<Move Type="Cumbia" Times="1" />
<Move Type="Mambo" Times="1" />
</Combo>
</Category>
<Category Type="Ending" Total="1">
<Combo Name="Standard_Ending" Moves="3">
<Move Type="Mambo" Times="2" />
<Move Type="TurnRight" Times="1" />
<Move Type="Mambo" Times="1" />
</Combo>
</Category>
</Combinations>
</DanceRules>
