<?xml version="1.0" ?>
<!--
  duet's salsa rules (LA style on1, media/salsa/moves.xml). The thesis' appendix 9 rules
  (../shared/fixtures/seed/rules.xml) had six moves and one combination a part; this graph joins
  the nineteen leader moves the way a class teaches them to be led: basics (Mambo, the side basic
  Rumba, the back basic Cumbia, the closed basic) lead to the open break and the cross-body lead;
  from those come the turns, the copa and the place changes; the shines (suzie q, cross-over,
  pasito, diagonal) follow each other with the hands free and go back to the basic. Each
  combination is a 32-count phrase (four 8-count moves): basics to open (Intro), a first turn or
  place change (Beginning), turn patterns, shines and the Cuban figures (Middle), a finish.
  Where the partner has a choice (her hook turn for a right turn, her own shine while he shines
  or turns) a move lists several Matches. The thesis pairs Pasito with Pasito_P; both step forward
  on every beat and their legs meet, so here she dances another shine to his Pasito.
-->
<DanceRules Tempo="150-220" Meter="4/4">
<MoveGraph Nodes="19">
<Move Type="Mambo" Active="True" IK="On" Edges="13" Matches="2">
<Edges>
<Edge Type="Rumba" />
<Edge Type="Cumbia" />
<Edge Type="ClosedBasic" />
<Edge Type="OpenBreak" />
<Edge Type="CrossBodyLead" />
<Edge Type="PartnerRightTurn" />
<Edge Type="PartnerLeftTurn" />
<Edge Type="InsideTurn" />
<Edge Type="TurnRight" />
<Edge Type="SuzieQ" />
<Edge Type="CrossOver" />
<Edge Type="Pasito" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="Mambo_P" />
<Match Type="FreeBasic_P" />
</Matches>
</Move>
<Move Type="Rumba" Active="True" IK="On" Edges="6" Matches="2">
<Edges>
<Edge Type="Cumbia" />
<Edge Type="ClosedBasic" />
<Edge Type="CrossBodyLead" />
<Edge Type="OpenBreak" />
<Edge Type="SuzieQ" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="Rumba_P" />
<Match Type="RumbaFree_P" />
</Matches>
</Move>
<Move Type="Cumbia" Active="True" IK="On" Edges="5" Matches="2">
<Edges>
<Edge Type="Rumba" />
<Edge Type="ClosedBasic" />
<Edge Type="OpenBreak" />
<Edge Type="CrossBodyLead" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="Cumbia_P" />
<Match Type="CumbiaFree_P" />
</Matches>
</Move>
<Move Type="Diagonal" Active="True" IK="On" Edges="4" Matches="1">
<Edges>
<Edge Type="SuzieQ" />
<Edge Type="CrossOver" />
<Edge Type="Rumba" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="Diagonal_P" />
</Matches>
</Move>
<Move Type="Pasito" Active="True" IK="On" Edges="5" Matches="2">
<Edges>
<Edge Type="Diagonal" />
<Edge Type="CrossOver" />
<Edge Type="SuzieQ" />
<Edge Type="Cumbia" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="SuzieQ_P" />
<Match Type="CrossOver_P" />
</Matches>
</Move>
<Move Type="TurnRight" Active="True" IK="On" Edges="4" Matches="2">
<Edges>
<Edge Type="Cumbia" />
<Edge Type="CrossBodyLead" />
<Edge Type="SuzieQ" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="SuzieQ_P" />
<Match Type="CrossOver_P" />
</Matches>
</Move>
<Move Type="ClosedBasic" Active="True" IK="On" Edges="5" Matches="1">
<Edges>
<Edge Type="Rumba" />
<Edge Type="Cumbia" />
<Edge Type="DileQueNo" />
<Edge Type="OpenBreak" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="ClosedBasic_P" />
</Matches>
</Move>
<Move Type="OpenBreak" Active="True" IK="On" Edges="7" Matches="1">
<Edges>
<Edge Type="CrossBodyLead" />
<Edge Type="PartnerRightTurn" />
<Edge Type="PartnerLeftTurn" />
<Edge Type="OutsideTurn" />
<Edge Type="Copa" />
<Edge Type="Enchufla" />
<Edge Type="SuzieQ" />
</Edges>
<Matches>
<Match Type="OpenBreak_P" />
</Matches>
</Move>
<Move Type="CrossBodyLead" Active="True" IK="On" Edges="9" Matches="1">
<Edges>
<Edge Type="CrossBodyLead" />
<Edge Type="InsideTurn" />
<Edge Type="OutsideTurn" />
<Edge Type="PartnerRightTurn" />
<Edge Type="Copa" />
<Edge Type="OpenBreak" />
<Edge Type="SuzieQ" />
<Edge Type="Cumbia" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="CrossBodyLead_P" />
</Matches>
</Move>
<Move Type="PartnerRightTurn" Active="True" IK="On" Edges="6" Matches="2">
<Edges>
<Edge Type="CrossBodyLead" />
<Edge Type="OpenBreak" />
<Edge Type="PartnerLeftTurn" />
<Edge Type="HookTurn" />
<Edge Type="Rumba" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="PartnerRightTurn_P" />
<Match Type="HookTurn_P" />
</Matches>
</Move>
<Move Type="PartnerLeftTurn" Active="True" IK="On" Edges="5" Matches="1">
<Edges>
<Edge Type="CrossBodyLead" />
<Edge Type="OpenBreak" />
<Edge Type="PartnerRightTurn" />
<Edge Type="Rumba" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="PartnerLeftTurn_P" />
</Matches>
</Move>
<Move Type="InsideTurn" Active="True" IK="On" Edges="5" Matches="1">
<Edges>
<Edge Type="CrossBodyLead" />
<Edge Type="OpenBreak" />
<Edge Type="OutsideTurn" />
<Edge Type="SuzieQ" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="InsideTurn_P" />
</Matches>
</Move>
<Move Type="OutsideTurn" Active="True" IK="On" Edges="4" Matches="1">
<Edges>
<Edge Type="CrossBodyLead" />
<Edge Type="InsideTurn" />
<Edge Type="CrossOver" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="OutsideTurn_P" />
</Matches>
</Move>
<Move Type="Copa" Active="True" IK="On" Edges="4" Matches="1">
<Edges>
<Edge Type="CrossBodyLead" />
<Edge Type="PartnerRightTurn" />
<Edge Type="Rumba" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="Copa_P" />
</Matches>
</Move>
<Move Type="HookTurn" Active="True" IK="On" Edges="4" Matches="2">
<Edges>
<Edge Type="SuzieQ" />
<Edge Type="CrossOver" />
<Edge Type="Cumbia" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="SuzieQ_P" />
<Match Type="CrossOver_P" />
</Matches>
</Move>
<Move Type="Enchufla" Active="True" IK="On" Edges="4" Matches="1">
<Edges>
<Edge Type="DileQueNo" />
<Edge Type="Enchufla" />
<Edge Type="ClosedBasic" />
<Edge Type="Rumba" />
</Edges>
<Matches>
<Match Type="Enchufla_P" />
</Matches>
</Move>
<Move Type="DileQueNo" Active="True" IK="On" Edges="4" Matches="1">
<Edges>
<Edge Type="Enchufla" />
<Edge Type="ClosedBasic" />
<Edge Type="OpenBreak" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="DileQueNo_P" />
</Matches>
</Move>
<Move Type="SuzieQ" Active="True" IK="On" Edges="6" Matches="3">
<Edges>
<Edge Type="CrossOver" />
<Edge Type="Pasito" />
<Edge Type="Diagonal" />
<Edge Type="SuzieQ" />
<Edge Type="TurnRight" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="SuzieQ_P" />
<Match Type="CrossOver_P" />
<Match Type="Pasito_P" />
</Matches>
</Move>
<Move Type="CrossOver" Active="True" IK="On" Edges="5" Matches="2">
<Edges>
<Edge Type="SuzieQ" />
<Edge Type="CrossOver" />
<Edge Type="Pasito" />
<Edge Type="HookTurn" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="CrossOver_P" />
<Match Type="SuzieQ_P" />
</Matches>
</Move>
</MoveGraph>
<Combinations>
<Category Type="Intro" Total="3">
<Combo Name="Basics" Moves="4">
<Move Type="Mambo" Times="1" />
<Move Type="Rumba" Times="1" />
<Move Type="Cumbia" Times="1" />
<Move Type="ClosedBasic" Times="1" />
</Combo>
<Combo Name="ClosedHold" Moves="4">
<Move Type="ClosedBasic" Times="1" />
<Move Type="Rumba" Times="1" />
<Move Type="OpenBreak" Times="1" />
<Move Type="CrossBodyLead" Times="1" />
</Combo>
<Combo Name="Open" Moves="3">
<Move Type="Mambo" Times="1" />
<Move Type="OpenBreak" Times="1" />
<Move Type="CrossBodyLead" Times="2" />
</Combo>
</Category>
<Category Type="Beginning" Total="5">
<Combo Name="FirstTurn" Moves="4">
<Move Type="Mambo" Times="1" />
<Move Type="OpenBreak" Times="1" />
<Move Type="PartnerRightTurn" Times="1" />
<Move Type="Rumba" Times="1" />
</Combo>
<Combo Name="CrossAndBack" Moves="3">
<Move Type="Rumba" Times="1" />
<Move Type="CrossBodyLead" Times="2" />
<Move Type="OpenBreak" Times="1" />
</Combo>
<Combo Name="LeftTurn" Moves="4">
<Move Type="OpenBreak" Times="1" />
<Move Type="PartnerLeftTurn" Times="1" />
<Move Type="CrossBodyLead" Times="1" />
<Move Type="InsideTurn" Times="1" />
</Combo>
<Combo Name="Cuban" Moves="4">
<Move Type="ClosedBasic" Times="1" />
<Move Type="DileQueNo" Times="1" />
<Move Type="Enchufla" Times="1" />
<Move Type="DileQueNo" Times="1" />
</Combo>
<Combo Name="Shines" Moves="4">
<Move Type="SuzieQ" Times="1" />
<Move Type="Pasito" Times="1" />
<Move Type="CrossOver" Times="1" />
<Move Type="Mambo" Times="1" />
</Combo>
</Category>
<Category Type="Middle" Total="7">
<Combo Name="Turns" Moves="4">
<Move Type="OpenBreak" Times="1" />
<Move Type="CrossBodyLead" Times="1" />
<Move Type="InsideTurn" Times="1" />
<Move Type="CrossBodyLead" Times="1" />
</Combo>
<Combo Name="Copa" Moves="4">
<Move Type="OpenBreak" Times="1" />
<Move Type="Copa" Times="1" />
<Move Type="CrossBodyLead" Times="1" />
<Move Type="OutsideTurn" Times="1" />
</Combo>
<Combo Name="Shines" Moves="2">
<Move Type="SuzieQ" Times="2" />
<Move Type="CrossOver" Times="2" />
</Combo>
<Combo Name="ShinesTwo" Moves="4">
<Move Type="Pasito" Times="1" />
<Move Type="Diagonal" Times="1" />
<Move Type="SuzieQ" Times="1" />
<Move Type="CrossOver" Times="1" />
</Combo>
<Combo Name="ShinesThree" Moves="4">
<Move Type="CrossOver" Times="1" />
<Move Type="Pasito" Times="1" />
<Move Type="SuzieQ" Times="1" />
<Move Type="TurnRight" Times="1" />
</Combo>
<Combo Name="Spins" Moves="4">
<Move Type="PartnerRightTurn" Times="1" />
<Move Type="HookTurn" Times="1" />
<Move Type="SuzieQ" Times="1" />
<Move Type="Mambo" Times="1" />
</Combo>
<Combo Name="Cuban" Moves="3">
<Move Type="DileQueNo" Times="1" />
<Move Type="Enchufla" Times="2" />
<Move Type="DileQueNo" Times="1" />
</Combo>
</Category>
<Category Type="Ending" Total="1">
<Combo Name="Finish" Moves="4">
<Move Type="OpenBreak" Times="1" />
<Move Type="CrossBodyLead" Times="1" />
<Move Type="PartnerRightTurn" Times="1" />
<Move Type="Mambo" Times="1" />
</Combo>
</Category>
</Combinations>
</DanceRules>
