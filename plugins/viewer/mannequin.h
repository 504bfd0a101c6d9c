// mannequin.h: simple motions made in memory on the built-in skeleton (duet/builtin_skeleton.h)
// — for the tests, the benchmark and viewer.mannequin{} (a way to see the viewer work without
// any example steps).
#pragma once

#include "duet/motion.h"

namespace duet::viewer {

// `seconds` of motion at `fps`: the built-in skeleton standing at (x, z) facing `yaw` (radians,
// duet/motion.h), swaying its hips and swinging its arms with period `period` seconds
// (0: perfectly still); the arms reach forward and down, so hands can be joined in front.
Motion mannequin_motion(double x, double z, double yaw, double seconds, double fps, double period);

} // namespace duet::viewer
