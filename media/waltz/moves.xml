<?xml version="1.0" ?>
<!--
  duet's waltz moves: a 3/4 dance written for duet (not from the thesis), in the thesis' format.
  Coordinates as FORMATS.md: the active foot lands at (DirX * SizeX, DirZ * SizeZ) from the
  support foot in its frame (+X forward, +Z right, cm); Rot relative to the support foot.
  Feet stand 20 cm apart. A box is six beats (two bars): forward, side, close; back, side,
  close. The side steps travel 30 cm, landing 50 cm from the support foot (Override Z="50").
  LeftBoxTurn is the same box turning 45 degrees to the left (counter-clockwise) on beats 1 and
  4, a quarter turn per box. The hesitations are one bar each: a step and a close, then
  stillness (Foot="2") on beat 3. The partner mirrors the leader: his forward is her back, his
  right her left. Both dancers hold each other (IK on both hands), except during the underarm
  turn (left hand only for him, right for her), which is not Active in the rules.
-->
<MoveDetails>
<Leader Total="5">
<Move Type="Box" SizeX="40" SizeZ="20" Beats="6">
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="1">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="2">
<Override X="0" Z="50" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="4">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="5">
<Override X="0" Z="50" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="6">
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="LeftBoxTurn" SizeX="40" SizeZ="20" Beats="6">
<Step Foot="0" DirX="1" DirZ="-1" Rot="45" Beat="1">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="2">
<Override X="0" Z="50" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="45" Beat="4">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="5">
<Override X="0" Z="50" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="6">
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="ForwardHesitation" SizeX="40" SizeZ="20" Beats="3">
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="1">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="2">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="3">
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="BackHesitation" SizeX="40" SizeZ="20" Beats="3">
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="1">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="2">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="3">
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="UnderarmTurn" SizeX="0" SizeZ="20" Beats="6">
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="1">
<Override X="20" Z="20" />
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="2">
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="4">
<Override X="20" Z="20" />
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="5">
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="6">
<IK Hand="Left" Target="Opposite" />
</Step>
</Move>
</Leader>
<Partner Total="5">
<Move Type="Box_P" SizeX="40" SizeZ="20" Beats="6">
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="1">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="2">
<Override X="0" Z="50" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="4">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="5">
<Override X="0" Z="50" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="6">
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="LeftBoxTurn_P" SizeX="40" SizeZ="20" Beats="6">
<Step Foot="1" DirX="-1" DirZ="1" Rot="45" Beat="1">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="2">
<Override X="0" Z="50" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="45" Beat="4">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="5">
<Override X="0" Z="50" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="6">
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="ForwardHesitation_P" SizeX="40" SizeZ="20" Beats="3">
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="1">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="2">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="3">
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="BackHesitation_P" SizeX="40" SizeZ="20" Beats="3">
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="1">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="2">
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="3">
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="UnderarmTurn_P" SizeX="0" SizeZ="20" Beats="6">
<Step Foot="1" DirX="1" DirZ="1" Rot="-70" Beat="1">
<Override X="15.6" Z="25.4" />
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-70" Beat="1.5">
<Override X="13" Z="17.4" />
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-70" Beat="2">
<Override X="12.6" Z="9.4" />
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-70" Beat="2.5">
<Override X="4.6" Z="11.8" />
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-80" Beat="3">
<Override X="10.3" Z="16.6" />
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="4">
<Override X="0" Z="20" />
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="5">
<Override X="0" Z="20" />
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="6">
<Override X="0" Z="20" />
<IK Hand="Right" Target="Opposite" />
</Step>
</Move>
</Partner>
<Both Total="0">
</Both>
</MoveDetails>
