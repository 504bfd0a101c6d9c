<?xml version="1.0" ?>
<!--
  duet's bachata: written for duet (not from the thesis), in the thesis' format. Eight beats a
  move: side, close, side, tap on 4; side, close, side, tap on 8. The taps are written as light
  closing steps (the format has no weightless touch): the tapping foot closes beside the other,
  so the next side step starts from there. Box goes forward on 3-4 and back on 7-8; Turn is a
  full turn to the right on 1-3 (hands free); in UnderarmTurn he dances the basic with his left
  hand holding her right while she turns.
-->
<MoveDetails>
<Leader Total="4">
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
<Move Type="Box" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="1">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="2">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="3">
<Override X="20" Z="20" />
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
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="7">
<Override X="20" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="8">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="Turn" SizeX="20" SizeZ="20" Beats="8">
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
<Override X="9.4" Z="13.4" />
</Step>
<Step Foot="0" DirX="1" DirZ="-1" Rot="-80" Beat="3">
<Override X="9.9" Z="11.7" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="4">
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
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="7">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="8">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="UnderarmTurn" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="1">
<Override X="0" Z="35" />
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="2">
<Override X="0" Z="20" />
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="3">
<Override X="0" Z="35" />
<IK Hand="Left" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="4">
<Override X="0" Z="20" />
<IK Hand="Left" Target="Opposite" />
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
</Leader>
<Partner Total="4">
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
<Move Type="Box_P" SizeX="20" SizeZ="20" Beats="8">
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="1">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="2">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="-1" DirZ="1" Rot="0" Beat="3">
<Override X="20" Z="20" />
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
<Step Foot="0" DirX="1" DirZ="-1" Rot="0" Beat="7">
<Override X="20" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="8">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="Turn_P" SizeX="20" SizeZ="20" Beats="8">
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
<Override X="9.4" Z="13.4" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="80" Beat="3">
<Override X="9.9" Z="11.7" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="4">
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
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="8">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
<Move Type="UnderarmTurn_P" SizeX="20" SizeZ="20" Beats="8">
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
<Override X="9.4" Z="13.4" />
</Step>
<Step Foot="1" DirX="1" DirZ="1" Rot="80" Beat="3">
<Override X="9.9" Z="11.7" />
</Step>
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="4">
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
<Step Foot="0" DirX="0" DirZ="-1" Rot="0" Beat="7">
<Override X="0" Z="35" />
<IK Hand="Both" Target="Opposite" />
</Step>
<Step Foot="1" DirX="0" DirZ="1" Rot="0" Beat="8">
<Override X="0" Z="20" />
<IK Hand="Both" Target="Opposite" />
</Step>
</Move>
</Partner>
</MoveDetails>
