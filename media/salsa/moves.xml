<?xml version="1.0" ?>
<!--
  duet's salsa moves: LA style "on1" (in a slot: the leader breaks forward on 1, the partner back;
  5-6-7 mirror 1-2-3, 4 and 8 are the pauses), with two figures of the Cuban (casino) set,
  enchufla and dile que no. The README's "The salsa moves" table says who does what and which
  hands are held where.

  The first six leader moves and their partner moves are the thesis' appendix 9 moves file
  (../shared/fixtures/seed/moves.xml) as printed, with two fixes:
  - Cumbia beats 2 and 6 and Cumbia_P beats 2 and 6: as printed, their Dir signs (Cumbia: (1,-1)
    and (1,1)) put the weight-change step on the wrong side of the foot that just turned 90
    degrees, so each Cumbia travelled 140 cm backwards. With the signs flipped ((-1,1) and
    (-1,-1); Cumbia_P mirrored) the replace step lands where that foot stood.
  - TurnRight's spin: as printed, two Rot="-179" steps on 2-3 turned 358 degrees, the left foot all
    of it in one step (the footplans would turn it 2 degrees the other way) and the move ended at
    -358. Here it is the spin of the other turns below: 1-and-2-and-3, each foot turning 150 degrees
    at most a step, ending at -360. TurnRight_P (no rule matches it) spins the same way on 5-and-6-and-7.

  A spin of 360 degrees over one count of three is several steps, on the beats and the "and"s
  between them, each turning its foot at most 150 degrees (lint refuses more than 180: the
  footplans place a foot by its wrapped turn, so 270 in one step would be danced as 90 the other way).

  The other moves: each step's X, Z, Rot are where the foot lands relative to the support foot
  (docs/formats.md); a turn's steps add up to whole turns (360 for a spin, 180 for a place
  change: the cross-body lead, enchufla and dile que no end with the partners in each other's
  place, all three at the same spot, his stance centre 20 cm forward and 40 cm to his left, so
  that any next one brings them back). Hands: <IK> on the partner's steps (her hand joins his
  facing one): Grip="cup" for a turn led by his left hand, "closed" for the closed hold.
-->
<MoveDetails>
<Leader Total="19">
<Move Type="Mambo" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="1">
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="2">
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="4">
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="5">
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="6">
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<Move Type="Rumba" SizeX="5" SizeZ="35" Beats="8">
<Step Foot="0" DirX="-1" DirZ="-1" Rot="0" Beat="1">
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="0" Beat="2">
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="4">
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="5">
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="6">
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<Move Type="Cumbia" SizeX="0" SizeZ="20" Beats="8">
<Step Foot="0" DirX="-1" DirZ="-1" Rot="90" Beat="1">
<Override X="35" Z="15" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-90" Beat="2">
<Override X="15" Z="35" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="4">
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-90" Beat="5">
<Override X="35" Z="20" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="90" Beat="6">
<Override X="20" Z="35" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<Move Type="Diagonal" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="1" DirZ="1" Rot="-45" Beat="1">
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="2">
</Step>
<Step Foot="1" DirX="1" DirZ="-1" Rot="45" Beat="3">
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="4">
</Step>
<Step Foot="0" DirX="1" DirZ="1" Rot="-45" Beat="5">
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="6">
</Step>
<Step Foot="1" DirX="1" DirZ="-1" Rot="45" Beat="7">
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="8">
</Step>
</Move>
<Move Type="Pasito" SizeX="20" SizeZ="10" Beats="8">
<Step Foot="0" DirX="1" DirZ="1" Rot="0" Beat="1">
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="2">
<Override X="20" Z="30" />
</Step>
<Step Foot="0" DirX="1" DirZ="1" Rot="0" Beat="3">
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="4">
<Override X="0" Z="20" />
</Step>
<Step Foot="1" DirX="1" DirZ="-1" Rot="0" Beat="5">
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="0" Beat="6">
<Override X="20" Z="30" />
</Step>
<Step Foot="1" DirX="1" DirZ="-1" Rot="0" Beat="7">
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="8">
<Override X="0" Z="20" />
</Step>
</Move>
<Move Type="TurnRight" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="1" DirZ="-1" Rot="-60" Beat="1">
<Override X="15" Z="20" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-70" Beat="1.5">
<Override X="3.2" Z="12.8" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-80" Beat="2">
<Override X="9.8" Z="11.7" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-70" Beat="2.5">
<Override X="9.4" Z="13.4" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-80" Beat="3">
<Override X="9" Z="16.6" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="4">
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="5">
<Override X="20" Z="20" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="6">
<Override X="15" Z="20" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<!-- closed-position basic: 1 L forward, 2 R replace, 3 L close; 5 R back, 6 L replace, 7 R close -->
<Move Type="ClosedBasic" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="1">
<Override X="15" Z="20" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="2">
<Override X="15" Z="20" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
<Override X="0" Z="20" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="5">
<Override X="15" Z="20" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="6">
<Override X="15" Z="20" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<!-- open break: 1 L back (away from her), 2 R replace, 3 L close; 5 R back, 6 L replace, 7 R close -->
<Move Type="OpenBreak" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="-1" DirZ="-1" Rot="0" Beat="1">
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="0" Beat="2">
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
<Override X="0" Z="20" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="5">
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="6">
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<!-- cross-body lead: 1 L forward, 2 R replace, 3 L steps out of the slot turning 90 left; 5 R, 6 L turn another 90 back into the slot, 7 R close: he faces the other way.
     His 5 steps back and out, 10 cm further from her line than his 3 (50 cm, not 40): she crosses in front of him on 5-6, and her pelvis
     travels between her footprints, not over them, so real bodies need that room (with the CMU steps the trunks came within 18 cm there).
     His 6 lands where it did, so the move ends as before. -->
<Move Type="CrossBodyLead" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="1">
<Override X="15" Z="20" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="2">
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="90" Beat="3">
<Override X="5" Z="50" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="0" Beat="5">
<Override X="10" Z="20" />
</Step>
<Step Foot="0" DirX="-1" DirZ="1" Rot="90" Beat="6">
<Override X="20" Z="10" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<!-- partner right turn: his basic (1 L forward, 5 R back a little); his left hand turns her clockwise over her head on 5-6-7 -->
<Move Type="PartnerRightTurn" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="1">
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="2">
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
<Override X="0" Z="20" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="5">
<Override X="10" Z="20" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="6">
<Override X="10" Z="20" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<!-- partner left turn: his basic; his left hand turns her counter-clockwise on 5-6-7 -->
<Move Type="PartnerLeftTurn" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="1">
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="2">
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
<Override X="0" Z="20" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="5">
<Override X="10" Z="20" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="6">
<Override X="10" Z="20" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<!-- inside turn: he leads with his left hand on 1-2-3, a small basic; she turns toward him (counter-clockwise) -->
<Move Type="InsideTurn" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="1">
<Override X="10" Z="20" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="2">
<Override X="10" Z="20" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
<Override X="0" Z="20" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="5">
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="6">
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<!-- outside turn: as the inside turn, the turn clockwise (away from him) -->
<Move Type="OutsideTurn" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="1">
<Override X="10" Z="20" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="2">
<Override X="10" Z="20" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
<Override X="0" Z="20" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="5">
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="6">
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<!-- copa: 1 L forward, 2 R replace, 3 L close drawing her in with his left hand; 5-6-7 back basic as she turns back -->
<Move Type="Copa" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="1">
<Override X="10" Z="20" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="2">
<Override X="10" Z="20" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
<Override X="0" Z="20" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="5">
<Override X="15" Z="20" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="6">
<Override X="15" Z="20" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<!-- leader's hook turn: 1 L forward, 2 R replace, 3 L turning a quarter right; 5 R, and L hooks behind, 6 R, and L: the spin a full turn clockwise travelling back to his place, 7 R close; hands free -->
<Move Type="HookTurn" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="1">
<Override X="20" Z="20" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="2">
<Override X="20" Z="20" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-90" Beat="3">
<Override X="18" Z="18" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-50" Beat="5">
<Override X="5.7" Z="18.4" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-85" Beat="5.5">
<Override X="12.8" Z="11.1" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-35" Beat="6">
<Override X="5.8" Z="15.3" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-100" Beat="6.5">
<Override X="8.3" Z="10.6" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<!-- enchufla: 1 L forward, 2 R replace a little to his left, 3 L 45 cm out to his left, out of her way, opening 30 degrees to the right;
     she passes him right shoulder to right shoulder on 4-5 (his right leg stands off her line from 2 on: before, it swung across
     her path on 4 and their legs came 0.3 cm apart); 5 R back, behind and to the right of the left (clear of it), 6 L around, a half turn right, 7 R close: they
     change places, he ending where the cross-body lead leaves him (so that any place change after it brings them back) -->
<Move Type="Enchufla" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="1">
<Override X="15" Z="20" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-15" Beat="2">
<Override X="15" Z="10" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="-15" Beat="3">
<Override X="6.8" Z="44.8" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-30" Beat="5">
<Override X="19.9" Z="11.5" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-120" Beat="6">
<Override X="32" Z="25.4" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<!-- dile que no: 1 L back, 2 R replace (closed hold), 3 L a quarter turn left out of her way; 5 R, 6 L another quarter turn, 7 R close.
     His 5 steps back and out, 50 cm from her line as in the cross-body lead (she walks across in front of him on 5-6). -->
<Move Type="DileQueNo" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="-1" DirZ="-1" Rot="0" Beat="1">
<Override X="15" Z="20" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="0" Beat="2">
<Override X="10" Z="20" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="90" Beat="3">
<Override X="5" Z="50" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="0" Beat="5">
<Override X="10" Z="20" />
</Step>
<Step Foot="0" DirX="-1" DirZ="1" Rot="90" Beat="6">
<Override X="20" Z="10" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<!-- suzie q (shine): 1 L crosses in front of R, 2 R side right, 3 L close; 5 R crosses in front of L, 6 L side left, 7 R close -->
<Move Type="SuzieQ" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="1" DirZ="-1" Rot="-25" Beat="1">
<Override X="8" Z="4" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="25" Beat="2">
<Override X="2.9" Z="25.1" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
<Override X="0" Z="20" />
</Step>
<Step Foot="1" DirX="1" DirZ="-1" Rot="25" Beat="5">
<Override X="8" Z="16" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="-25" Beat="6">
<Override X="5.6" Z="7" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<!-- cross-over (shine): 1 L crosses over in front of R, 2 R replace, 3 L back to place; 5 R crosses over L, 6 L replace, 7 R close -->
<Move Type="CrossOver" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="1" DirZ="1" Rot="-30" Beat="1">
<Override X="10" Z="2" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="30" Beat="2">
<Override X="9.7" Z="3.3" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="3">
<Override X="0.1" Z="20" />
</Step>
<Step Foot="1" DirX="1" DirZ="-1" Rot="30" Beat="5">
<Override X="10" Z="2" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="-30" Beat="6">
<Override X="9.7" Z="3.3" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
</Leader>
<Partner Total="22">
<Move Type="Mambo_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="1">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="2">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="4">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="5">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="6">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="Rumba_P" SizeX="5" SizeZ="35" Beats="8">
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="1">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="2">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="4">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="0" Beat="5">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="0" Beat="6">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="Cumbia_P" SizeX="0" SizeZ="20" Beats="8">
<Step Foot="1" DirX="-1" DirZ="1" Rot="-90" Beat="1">
<Override X="35" Z="15" />
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="90" Beat="2">
<Override X="15" Z="35" />
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="4">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="90" Beat="5">
<Override X="35" Z="20" />
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-90" Beat="6">
<Override X="20" Z="35" />
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="Diagonal_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="1" DirZ="-1" Rot="45" Beat="1">
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="2">
</Step>
<Step Foot="0" DirX="1" DirZ="1" Rot="-45" Beat="3">
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="4">
</Step>
<Step Foot="1" DirX="1" DirZ="-1" Rot="45" Beat="5">
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="6">
</Step>
<Step Foot="0" DirX="1" DirZ="1" Rot="-45" Beat="7">
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="8">
</Step>
</Move>
<Move Type="Pasito_P" SizeX="20" SizeZ="10" Beats="8">
<Step Foot="0" DirX="1" DirZ="1" Rot="0" Beat="1">
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="2">
<Override X="20" Z="30" />
</Step>
<Step Foot="0" DirX="1" DirZ="1" Rot="0" Beat="3">
<Override X="20" Z="10" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="4">
</Step>
<Step Foot="1" DirX="1" DirZ="-1" Rot="0" Beat="5">
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="0" Beat="6">
<Override X="20" Z="30" />
</Step>
<Step Foot="1" DirX="1" DirZ="-1" Rot="0" Beat="7">
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="8">
<Override X="0" Z="20" />
</Step>
</Move>
<Move Type="TurnRight_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="1">
<Override X="20" Z="20" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="2">
<Override X="20" Z="20" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="-40" Beat="3">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="4">
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-40" Beat="5">
<Override X="2.5" Z="28.2" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-120" Beat="5.5">
<Override X="0.6" Z="6.6" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-30" Beat="6">
<Override X="9.7" Z="20.4" />
</Step>
<Step Foot="1" DirX="-1" DirZ="-1" Rot="-130" Beat="6.5">
<Override X="4.5" Z="0.3" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="20.1" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<!-- the side basic, hands free: the thesis' Rumba_P without its hold -->
<Move Type="RumbaFree_P" SizeX="5" SizeZ="35" Beats="8">
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="1">
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="2">
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="4">
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="0" Beat="5">
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="0" Beat="6">
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<!-- the back basic, hands free: the thesis' Cumbia_P without its hold -->
<Move Type="CumbiaFree_P" SizeX="0" SizeZ="20" Beats="8">
<Step Foot="1" DirX="-1" DirZ="1" Rot="-90" Beat="1">
<Override X="35" Z="15" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="90" Beat="2">
<Override X="15" Z="35" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3">
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="4">
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="90" Beat="5">
<Override X="35" Z="20" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-90" Beat="6">
<Override X="20" Z="35" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<!-- closed hold (his left and her right joined, his right on her back, her left on his shoulder) -->
<Move Type="ClosedBasic_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="1">
<Override X="15" Z="20" />
<IK Hand="Both" Target="Opposite" Grip="closed" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="2">
<Override X="15" Z="20" />
<IK Hand="Both" Target="Opposite" Grip="closed" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" Grip="closed" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="5">
<Override X="15" Z="20" />
<IK Hand="Both" Target="Opposite" Grip="closed" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="6">
<Override X="15" Z="20" />
<IK Hand="Both" Target="Opposite" Grip="closed" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" Grip="closed" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
<IK Hand="Both" Target="Opposite" Grip="closed" />
</Step>
</Move>
<!-- the basic, hands free: 1 R back, 2 L replace, 3 R close; 5 L forward, 6 R replace, 7 L close -->
<Move Type="FreeBasic_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="1">
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="2">
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3">
<Override X="0" Z="20" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="5">
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="6">
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<!-- open break: 1 R back, 2 L replace, 3 R close; 5 L forward, 6 R replace, 7 L close; her right in his left -->
<Move Type="OpenBreak_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="1">
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="2">
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3">
<Override X="0" Z="20" />
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="5">
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="6">
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="20" />
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
<IK Hand="Right" Target="Opposite" />
</Step>
</Move>
<!-- cross-body lead: 1 R back, 2 L replace, 3 R forward; 5 L forward past him, 6 R turns a half turn left, 7 L close: she ends where he stood -->
<Move Type="CrossBodyLead_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="1">
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="2">
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="30" Beat="3">
<Override X="30" Z="20" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="60" Beat="5">
<Override X="38.5" Z="6.7" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="90" Beat="6">
<Override X="45.1" Z="60" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="20" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
</Move>
<!-- right turn: 1 R back, 2 L replace, 3 R forward turning a quarter right (prep); 5 L, and R, 6 L, and R: the spin on the spot a full turn clockwise, 7 L close, her hand in his until the next move -->
<Move Type="PartnerRightTurn_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="1">
<Override X="20" Z="20" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="2">
<Override X="20" Z="20" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-90" Beat="3">
<Override X="10" Z="10" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-50" Beat="5">
<Override X="7.7" Z="16.4" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-85" Beat="5.5">
<Override X="10" Z="10.9" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-35" Beat="6">
<Override X="5.7" Z="18.2" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-100" Beat="6.5">
<Override X="9.8" Z="8.3" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="20" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
</Move>
<!-- hook turn: as the right turn, but on the and of 5 the right foot hooks close behind the left and she spins on both balls, 7 L close, her hand in his until the next move -->
<Move Type="HookTurn_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="1">
<Override X="20" Z="20" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="2">
<Override X="20" Z="20" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-90" Beat="3">
<Override X="2" Z="18" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="-50" Beat="5">
<Override X="0.3" Z="8.4" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-85" Beat="5.5">
<Override X="5" Z="10.4" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-35" Beat="6">
<Override X="5.8" Z="13.2" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-100" Beat="6.5">
<Override X="9.8" Z="8.3" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="20" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
</Move>
<!-- left turn: 1 R back, 2 L replace, 3 R forward turning a quarter left; 5 L, and R, 6 L, and R: a full turn counter-clockwise, 7 L close, her hand in his until the next move -->
<Move Type="PartnerLeftTurn_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="1">
<Override X="20" Z="20" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="2">
<Override X="20" Z="20" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="90" Beat="3">
<Override X="10" Z="10" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="50" Beat="5">
<Override X="7.7" Z="16.4" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="85" Beat="5.5">
<Override X="10" Z="10.9" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="35" Beat="6">
<Override X="5.7" Z="18.2" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="100" Beat="6.5">
<Override X="9.8" Z="8.3" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="20" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
</Move>
<!-- inside turn: 1 R, and L, 2 R, and L, 3 R: a full turn counter-clockwise on the spot; 5 L forward (its last 60 degrees), 6 R replace, 7 L close, hands free after the turn -->
<Move Type="InsideTurn_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="1" DirZ="1" Rot="90" Beat="1">
<Override X="10" Z="10" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="60" Beat="1.5">
<Override X="8.7" Z="15" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="70" Beat="2">
<Override X="9.4" Z="13.5" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="80" Beat="2.5">
<Override X="9.8" Z="11.7" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="60" Beat="3">
<Override X="8.7" Z="15" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="5">
<Override X="20" Z="20" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="6">
<Override X="20" Z="20" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<!-- outside turn: 1 R, and L, 2 R, and L, 3 R: a full turn clockwise on the spot; 5 L forward (its last 60 degrees), 6 R replace, 7 L close, hands free after the turn -->
<Move Type="OutsideTurn_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="-1" DirZ="1" Rot="-90" Beat="1">
<Override X="10" Z="10" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-60" Beat="1.5">
<Override X="8.7" Z="15" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-70" Beat="2">
<Override X="9.4" Z="13.5" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-80" Beat="2.5">
<Override X="9.8" Z="11.7" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-60" Beat="3">
<Override X="8.7" Z="15" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="5">
<Override X="20" Z="20" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="6">
<Override X="20" Z="20" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<!-- copa: 1 R back, 2 L forward turning right, 3 R a half turn right (her back to him); 5 L turning back, 6 R facing him, 7 L close -->
<Move Type="Copa_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="1">
<Override X="10" Z="20" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-80" Beat="2">
<Override X="29.8" Z="11.7" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-90" Beat="3">
<Override X="8.3" Z="0.1" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="80" Beat="5">
<Override X="9.8" Z="11.7" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="90" Beat="6">
<Override X="10" Z="29.9" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="20" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
</Move>
<!-- enchufla: 1 R back, 2 L replace, 3 R forward, turning 30 degrees right; 5 L forward past him, right shoulder to right shoulder,
     45 cm to the side of his line, his left hand over her head; 6 R around him, a half turn right to face him, 7 L close: she
     ends where the cross-body lead leaves her -->
<Move Type="Enchufla_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="1">
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="2">
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="-30" Beat="3">
<Override X="35" Z="5" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-30" Beat="5">
<Override X="33.3" Z="42.3" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="1" DirX="1" DirZ="-1" Rot="-120" Beat="6">
<Override X="65.1" Z="2.8" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="20" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
</Move>
<!-- dile que no: 1 R forward, 2 L replace (closed hold), 3 R forward; 5 L across in front of him, 6 R a half turn left, 7 L close -->
<Move Type="DileQueNo_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="1" DirZ="1" Rot="0" Beat="1">
<Override X="15" Z="20" />
<IK Hand="Both" Target="Opposite" Grip="closed" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="0" Beat="2">
<Override X="15" Z="20" />
<IK Hand="Both" Target="Opposite" Grip="closed" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="30" Beat="3">
<Override X="30" Z="20" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="60" Beat="5">
<Override X="38.5" Z="6.7" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="90" Beat="6">
<Override X="45.1" Z="60" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="20" />
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
<IK Hand="Right" Target="Opposite" Grip="cup" />
</Step>
</Move>
<!-- suzie q (shine), mirrored: she travels to her left as he travels to his right -->
<Move Type="SuzieQ_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="1" DirZ="1" Rot="25" Beat="1">
<Override X="8" Z="4" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-25" Beat="2">
<Override X="2.9" Z="25.1" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3">
<Override X="0" Z="20" />
</Step>
<Step Foot="0" DirX="1" DirZ="1" Rot="-25" Beat="5">
<Override X="8" Z="16" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="25" Beat="6">
<Override X="5.6" Z="7" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
<!-- cross-over (shine), mirrored -->
<Move Type="CrossOver_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="1" DirZ="-1" Rot="30" Beat="1">
<Override X="10" Z="2" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="-30" Beat="2">
<Override X="9.7" Z="3.3" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="0" Beat="3">
<Override X="0.1" Z="20" />
</Step>
<Step Foot="0" DirX="1" DirZ="1" Rot="-30" Beat="5">
<Override X="10" Z="2" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="30" Beat="6">
<Override X="9.7" Z="3.3" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="20" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
</Partner>
</MoveDetails>
