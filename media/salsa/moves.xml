<?xml version="1.0" ?>
<!--
  duet's salsa moves: the thesis' appendix 9 moves file (../shared/fixtures/seed/moves.xml),
  unchanged. Checked and kept as printed: every move has Beats="8" and a step on each beat;
  all Dir values are -1, 0 or 1, Foot 0, 1 or 2, Rot in (-180, 180]; the Total counts agree.
  TurnRight's two Rot="-179" steps (beats 2-3; TurnRight_P beats 6-7) add up to one full
  spin, the sign choosing the clockwise direction: intended, not a slip. Pasito_P's beat 3
  <Override X="20" Z="10" /> repeats the default size: redundant, harmless, kept.
  Fixed: Cumbia beats 2 and 6 and Cumbia_P beats 2 and 6. As printed, their Dir signs
  (Cumbia: (1,-1) and (1,1)) put the weight-change step on the wrong side of the foot that
  just turned 90 degrees, so each Cumbia travelled 140 cm backwards and the partners, who
  mirror each other, ended 280 cm further apart. With the signs flipped ((-1,1) and (-1,-1);
  Cumbia_P mirrored) the replace step lands exactly where that foot stood, as a cumbia's
  does, and the move returns to neutral like Mambo and Rumba.
-->
<MoveDetails>
<Leader Total="6">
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
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="1">
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-179" Beat="2">
</Step>
<Step Foot="0" DirX="0" DirZ="1" Rot="-179" Beat="3">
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
</Leader>
<Partner Total="6">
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
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="2">
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3">
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="4">
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="5">
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-179" Beat="6">
</Step>
<Step Foot="0" DirX="0" DirZ="1" Rot="-179" Beat="7">
</Step>
<Step Foot="2" DirX="0" DirZ="0" Rot="0" Beat="8">
</Step>
</Move>
</Partner>
<Both Total="0">
</Both>
</MoveDetails>
