// mannequin.h: a small CMU-named skeleton and simple motions made in memory — for the tests,
// the benchmark and viewer.mannequin{} (a way to see the viewer work without mocap).
#pragma once

#include "duet/motion.h"

namespace duet::viewer {

// A 20-joint skeleton with the CMU names (Hips, LeftUpLeg, ..., Head, LeftArm, ...), standing
// about 170 cm tall, facing +X (its left side towards -Z), centimetres.
Skeleton mannequin_skeleton();

// `seconds` of motion at `fps`: the mannequin standing at (x, z) facing `yaw` (radians), swaying
// its hips and swinging its arms with period `period` seconds (0: perfectly still).
Motion mannequin_motion(double x, double z, double yaw, double seconds, double fps, double period);

} // namespace duet::viewer
