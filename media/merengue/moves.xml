<?xml version="1.0" ?>
<!--
  duet's merengue: written for duet (not from the thesis), in the thesis' format. A step on every
  beat: March steps in place, SideBasic travels left then back, Turn is a full turn to the right
  on 1-4 for both, and in UnderarmTurn he marches with her right hand in his left while she
  turns under his arm.
-->
<MoveDetails>
<Leader Total="4">
<Move Type="March" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="1">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="2">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="4">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="6">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="8">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="SideBasic" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="1">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="2">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="4">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="5">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="6">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="8">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="Turn" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="1" DirZ="-1" Rot="-60" Beat="1">
<Override X="8.7" Z="15" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-60" Beat="1.5">
<Override X="8.7" Z="15" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-60" Beat="2">
<Override X="8.7" Z="15" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-60" Beat="2.5">
<Override X="8.7" Z="15" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-60" Beat="3">
<Override X="8.7" Z="15" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="-60" Beat="4">
<Override X="8.7" Z="15" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="6">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="8">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="UnderarmTurn" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="1">
<Override X="0" Z="20" />
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="2">
<Override X="0" Z="20" />
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
<Override X="0" Z="20" />
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="4">
<Override X="0" Z="20" />
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="6">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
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
<Move Type="March_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="1">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="2">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="4">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="6">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="8">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="SideBasic_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="1">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="2">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="3">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="4">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="5">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="6">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="8">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="Turn_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="1" DirZ="1" Rot="60" Beat="1">
<Override X="8.7" Z="15" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="60" Beat="1.5">
<Override X="8.7" Z="15" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="60" Beat="2">
<Override X="8.7" Z="15" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="60" Beat="2.5">
<Override X="8.7" Z="15" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="60" Beat="3">
<Override X="8.7" Z="15" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="60" Beat="4">
<Override X="8.7" Z="15" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="6">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="8">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="UnderarmTurn_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="1" DirZ="1" Rot="60" Beat="1">
<Override X="8.7" Z="15" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="60" Beat="1.5">
<Override X="8.7" Z="15" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="60" Beat="2">
<Override X="8.7" Z="15" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="60" Beat="2.5">
<Override X="8.7" Z="15" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="60" Beat="3">
<Override X="8.7" Z="15" />
</Step>
<Step Foot="0" DirX="-1" DirZ="-1" Rot="60" Beat="4">
<Override X="8.7" Z="15" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="5">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="6">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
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
