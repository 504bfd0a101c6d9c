// duet/builtin_skeleton.h: the one skeleton duet makes itself, for the built-in example steps
// (stepspace's procedural model) and the viewer's mannequin.
//
// The joint names, hierarchy and channel layout of the CMU motion-capture conversions duet reads
// (Hips, LHipJoint, LeftUpLeg, LeftLeg, LeftFoot, LeftToeBase, ..., LowerBack, Spine, Spine1,
// Neck, Neck1, Head, LeftShoulder, LeftArm, LeftForeArm, LeftHand, ... RThumb: 31 joints), with
// our own round bone lengths in cm. Rest pose (all rotations identity): standing, facing +Z,
// its left side towards +X, arms straight out to the sides (a T-pose), feet flat.
#pragma once

#include "duet/motion.h"

namespace duet {

namespace builtin {
// Bone lengths (cm). The ankle joint stands kAnkleHeight above the sole; the toe joint 5 cm
// below the ankle and 12 cm in front of it.
constexpr double kThigh = 42, kShin = 41, kAnkleHeight = 8, kHipDrop = 8, kHipSide = 9;
// Hips height at which the toes touch the floor with straight legs.
constexpr double kStandingHips = kAnkleHeight + kHipDrop + kThigh + kShin;
} // namespace builtin

Skeleton builtin_skeleton();

} // namespace duet
