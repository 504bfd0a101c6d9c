<?xml version="1.0" ?>
<!--
  duet's salsa rules (LA style on1, media/salsa/moves.xml). The thesis' appendix 9 rules
  (../shared/fixtures/seed/rules.xml) had six moves and one combination a part; this graph joins
  the nineteen leader moves the way a class teaches them to be led: basics (Mambo, the side basic
  Rumba, the back basic Cumbia, the closed basic) lead to the open break, the cross-body lead and
  a first turn; from those come the turns, the copa and the place changes; the shines (suzie q,
  cross-over, pasito, diagonal) follow each other with the hands free and go back to a basic.
  Each move has five to nine ways on and is reached from about as many, so that an independent
  move is seldom the same few: on the default song no move takes more than 30 % of a plan and at
  least ten different ones appear in nearly every plan (tests/lua/danceplan_salsa_repertoire.lua).
  The time groups are the salsa song's sections (media/songs/make_salsa.lua writes them as markers):
  basics to open (Intro), first turns, the place changes and back, the Cuban figures (Verse), turn
  patterns, the copa, spins and shines (Montuno), a finish (Ending). Each combination is a 32-count
  phrase (four 8-count moves). Every place change ends at the same spot (the cross-body lead's), so
  the next one brings the couple back; of the two endings, Finish changes places once and
  FinishInPlace not at all, and the generator closes with the one that leaves the couple where it
  started.
  Where the partner has a choice (her hook turn for a right turn, her own shine while he shines
  or turns) a move lists several Matches. The thesis pairs Pasito with Pasito_P; both step forward
  on every beat and their legs meet, so here she dances another shine to his Pasito.
-->
<DanceRules Tempo="150-220" Meter="4/4">
<MoveGraph Nodes="19">
<Move Type="Mambo" Active="True" IK="On" Edges="9" Matches="2">
<Edges>
<Edge Type="Rumba" />
<Edge Type="Cumbia" />
<Edge Type="ClosedBasic" />
<Edge Type="OpenBreak" />
<Edge Type="CrossBodyLead" />
<Edge Type="PartnerRightTurn" />
<Edge Type="TurnRight" />
<Edge Type="SuzieQ" />
<Edge Type="Diagonal" />
</Edges>
<Matches>
<Match Type="Mambo_P" />
<Match Type="FreeBasic_P" />
</Matches>
</Move>
<Move Type="Rumba" Active="True" IK="On" Edges="7" Matches="2">
<Edges>
<Edge Type="Cumbia" />
<Edge Type="ClosedBasic" />
<Edge Type="CrossBodyLead" />
<Edge Type="OpenBreak" />
<Edge Type="Copa" />
<Edge Type="TurnRight" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="Rumba_P" />
<Match Type="RumbaFree_P" />
</Matches>
</Move>
<Move Type="Cumbia" Active="True" IK="On" Edges="6" Matches="2">
<Edges>
<Edge Type="Rumba" />
<Edge Type="ClosedBasic" />
<Edge Type="OpenBreak" />
<Edge Type="Diagonal" />
<Edge Type="PartnerRightTurn" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="Cumbia_P" />
<Match Type="CumbiaFree_P" />
</Matches>
</Move>
<Move Type="Diagonal" Active="True" IK="On" Edges="5" Matches="1">
<Edges>
<Edge Type="SuzieQ" />
<Edge Type="CrossOver" />
<Edge Type="Pasito" />
<Edge Type="Rumba" />
<Edge Type="TurnRight" />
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
<Edge Type="HookTurn" />
</Edges>
<Matches>
<Match Type="SuzieQ_P" />
<Match Type="CrossOver_P" />
</Matches>
</Move>
<Move Type="TurnRight" Active="True" IK="On" Edges="6" Matches="2">
<Edges>
<Edge Type="Cumbia" />
<Edge Type="CrossOver" />
<Edge Type="SuzieQ" />
<Edge Type="Rumba" />
<Edge Type="Pasito" />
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
<Edge Type="InsideTurn" />
</Edges>
<Matches>
<Match Type="OpenBreak_P" />
</Matches>
</Move>
<Move Type="CrossBodyLead" Active="True" IK="On" Edges="8" Matches="1">
<Edges>
<Edge Type="CrossBodyLead" />
<Edge Type="InsideTurn" />
<Edge Type="OutsideTurn" />
<Edge Type="PartnerRightTurn" />
<Edge Type="PartnerLeftTurn" />
<Edge Type="Copa" />
<Edge Type="HookTurn" />
<Edge Type="Cumbia" />
</Edges>
<Matches>
<Match Type="CrossBodyLead_P" />
</Matches>
</Move>
<Move Type="PartnerRightTurn" Active="True" IK="On" Edges="6" Matches="2">
<Edges>
<Edge Type="CrossBodyLead" />
<Edge Type="PartnerLeftTurn" />
<Edge Type="HookTurn" />
<Edge Type="Rumba" />
<Edge Type="OutsideTurn" />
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
<Edge Type="PartnerRightTurn" />
<Edge Type="Copa" />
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
<Edge Type="OutsideTurn" />
<Edge Type="SuzieQ" />
<Edge Type="TurnRight" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="InsideTurn_P" />
</Matches>
</Move>
<Move Type="OutsideTurn" Active="True" IK="On" Edges="6" Matches="1">
<Edges>
<Edge Type="CrossBodyLead" />
<Edge Type="InsideTurn" />
<Edge Type="CrossOver" />
<Edge Type="Copa" />
<Edge Type="Rumba" />
<Edge Type="PartnerLeftTurn" />
</Edges>
<Matches>
<Match Type="OutsideTurn_P" />
</Matches>
</Move>
<Move Type="Copa" Active="True" IK="On" Edges="5" Matches="1">
<Edges>
<Edge Type="CrossBodyLead" />
<Edge Type="PartnerRightTurn" />
<Edge Type="OutsideTurn" />
<Edge Type="Rumba" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="Copa_P" />
</Matches>
</Move>
<Move Type="HookTurn" Active="True" IK="On" Edges="5" Matches="2">
<Edges>
<Edge Type="SuzieQ" />
<Edge Type="CrossOver" />
<Edge Type="Cumbia" />
<Edge Type="Diagonal" />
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
<Move Type="DileQueNo" Active="True" IK="On" Edges="5" Matches="1">
<Edges>
<Edge Type="Enchufla" />
<Edge Type="ClosedBasic" />
<Edge Type="OpenBreak" />
<Edge Type="Copa" />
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
<Edge Type="TurnRight" />
<Edge Type="HookTurn" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="SuzieQ_P" />
<Match Type="CrossOver_P" />
<Match Type="Pasito_P" />
</Matches>
</Move>
<Move Type="CrossOver" Active="True" IK="On" Edges="6" Matches="2">
<Edges>
<Edge Type="SuzieQ" />
<Edge Type="Pasito" />
<Edge Type="HookTurn" />
<Edge Type="Diagonal" />
<Edge Type="TurnRight" />
<Edge Type="Mambo" />
</Edges>
<Matches>
<Match Type="CrossOver_P" />
<Match Type="SuzieQ_P" />
</Matches>
</Move>
</MoveGraph>
<Combinations>
<Category Type="Intro" Total="4">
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
<Move Type="Cumbia" Times="1" />
<Move Type="OpenBreak" Times="1" />
<Move Type="CrossBodyLead" Times="2" />
</Combo>
<Combo Name="SideAndBack" Moves="4">
<Move Type="Rumba" Times="1" />
<Move Type="Cumbia" Times="1" />
<Move Type="Diagonal" Times="1" />
<Move Type="SuzieQ" Times="1" />
</Combo>
</Category>
<Category Type="Verse" Total="5">
<Combo Name="FirstTurn" Moves="4">
<Move Type="Mambo" Times="1" />
<Move Type="OpenBreak" Times="1" />
<Move Type="PartnerRightTurn" Times="1" />
<Move Type="Rumba" Times="1" />
</Combo>
<Combo Name="CrossAndBack" Moves="3">
<Move Type="Rumba" Times="1" />
<Move Type="CrossBodyLead" Times="2" />
<Move Type="Copa" Times="1" />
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
<Move Type="ClosedBasic" Times="1" />
</Combo>
<Combo Name="Shines" Moves="4">
<Move Type="SuzieQ" Times="1" />
<Move Type="Pasito" Times="1" />
<Move Type="Diagonal" Times="1" />
<Move Type="TurnRight" Times="1" />
</Combo>
</Category>
<Category Type="Montuno" Total="9">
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
<Combo Name="Shines" Moves="4">
<Move Type="SuzieQ" Times="1" />
<Move Type="CrossOver" Times="1" />
<Move Type="Diagonal" Times="1" />
<Move Type="Pasito" Times="1" />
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
<Combo Name="OutsideIn" Moves="4">
<Move Type="OpenBreak" Times="1" />
<Move Type="OutsideTurn" Times="1" />
<Move Type="InsideTurn" Times="1" />
<Move Type="CrossBodyLead" Times="1" />
</Combo>
<Combo Name="Hooks" Moves="4">
<Move Type="CrossOver" Times="1" />
<Move Type="HookTurn" Times="1" />
<Move Type="Diagonal" Times="1" />
<Move Type="TurnRight" Times="1" />
</Combo>
</Category>
<Category Type="Ending" Total="2">
<Combo Name="Finish" Moves="4">
<Move Type="OpenBreak" Times="1" />
<Move Type="CrossBodyLead" Times="1" />
<Move Type="PartnerRightTurn" Times="1" />
<Move Type="Mambo" Times="1" />
</Combo>
<Combo Name="FinishInPlace" Moves="4">
<Move Type="OpenBreak" Times="1" />
<Move Type="PartnerRightTurn" Times="1" />
<Move Type="PartnerLeftTurn" Times="1" />
<Move Type="Mambo" Times="1" />
</Combo>
</Category>
</Combinations>
</DanceRules>
