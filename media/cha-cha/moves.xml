<?xml version="1.0" ?>
<!--
  duet's cha-cha: written for duet (not from the thesis), in the thesis' format, in the
  "1, 2, 3-and-4" count: rock forward on 1, replace on 2, the chasse "3-and-4" to the left
  (Beat="3", the half-beat step Beat="3.5", Beat="4"), rock back on 5, replace on 6, and
  "7-and-8" to the right (Beat="7", "7.5", "8"). Each chasse is side, close, and a step in place
  on its last count, so that every move ends in the stance it began from (feet 20 cm apart).
  NewYork opens 45 degrees on the rocks (one hand held), HandToHand opens the other way stepping
  back, SpotTurn turns a full turn to the right on 1-3 with the hands free. Step sizes are
  Overrides: the steps were laid out as world foot positions.
-->
<MoveDetails>
<Leader Total="4">
<Move Type="Basic" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="1">
<Override X="20" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="2">
<Override X="20" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3.5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="4">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="5">
<Override X="20" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="6">
<Override X="20" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7.5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="8">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="NewYork" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="1" DirZ="-1" Rot="-45" Beat="1">
<Override X="10" Z="5" />
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="45" Beat="2">
<Override X="3.5" Z="10.6" />
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3.5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="4">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="45" Beat="5">
<Override X="10" Z="5" />
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="-45" Beat="6">
<Override X="3.5" Z="10.6" />
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7.5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="8">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="HandToHand" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="-1" DirZ="-1" Rot="45" Beat="1">
<Override X="15" Z="25" />
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-45" Beat="2">
<Override X="7.1" Z="28.3" />
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3.5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="4">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-45" Beat="5">
<Override X="15" Z="5" />
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="45" Beat="6">
<Override X="7.1" Z="14.1" />
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7.5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="8">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="SpotTurn" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="1" DirZ="-1" Rot="-70" Beat="1">
<Override X="9.4" Z="13.4" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-70" Beat="1.5">
<Override X="9.4" Z="13.4" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-70" Beat="2">
<Override X="9.4" Z="13.4" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-70" Beat="2.5">
<Override X="5.9" Z="19.5" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-80" Beat="3">
<Override X="17.7" Z="13.1" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3.5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="4">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="5">
<Override X="20" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="6">
<Override X="20" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7.5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="8">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
</Leader>
<Partner Total="4">
<Move Type="Basic_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="1">
<Override X="20" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="2">
<Override X="20" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3.5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="4">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="5">
<Override X="20" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="6">
<Override X="20" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7.5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="8">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="NewYork_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="-1" DirZ="1" Rot="45" Beat="1">
<Override X="10" Z="5" />
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="0" DirX="1" DirZ="1" Rot="-45" Beat="2">
<Override X="10.6" Z="3.5" />
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3.5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="4">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="-45" Beat="5">
<Override X="10" Z="5" />
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="1" DirX="1" DirZ="-1" Rot="45" Beat="6">
<Override X="10.6" Z="3.5" />
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7.5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="8">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="HandToHand_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="1" DirZ="1" Rot="-45" Beat="1">
<Override X="15" Z="25" />
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="45" Beat="2">
<Override X="28.3" Z="7.1" />
<IK Hand="Right" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3.5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="4">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="45" Beat="5">
<Override X="15" Z="5" />
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="1" DirX="-1" DirZ="-1" Rot="-45" Beat="6">
<Override X="14.1" Z="7.1" />
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7.5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="8">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="SpotTurn_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="1" DirZ="1" Rot="70" Beat="1">
<Override X="9.4" Z="13.4" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="70" Beat="1.5">
<Override X="9.4" Z="13.4" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="70" Beat="2">
<Override X="9.4" Z="13.4" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="70" Beat="2.5">
<Override X="5.9" Z="19.5" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="80" Beat="3">
<Override X="17.7" Z="13.1" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3.5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="4">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="5">
<Override X="20" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="6">
<Override X="20" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7.5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="8">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
</Partner>
</MoveDetails>
