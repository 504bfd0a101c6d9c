// duet/joints.h: a skeleton's joints by what they are (their role), whatever the file calls them.
//
// Every plug-in that needs "the left ankle" or "the right wrist" asks here, so a skeleton with
// other joint names needs one new alias in one table (joints.cpp), not a change in each plug-in.
// The first alias of each role is the CMU name, which the built-in skeleton and the BVH files
// duet writes use.
#pragma once

#include "duet/motion.h"

#include <string>
#include <string_view>
#include <vector>

namespace duet {

enum class JointRole {
    Hips,
    LeftThigh, LeftKnee, LeftAnkle, LeftToe,     // thigh = the hip joint that turns the upper leg
    RightThigh, RightKnee, RightAnkle, RightToe,
    Spine, Chest, Neck, UpperNeck, Head,         // upper neck: CMU Neck1, between Neck and Head
    LeftShoulder, LeftElbow, LeftWrist,          // shoulder = the joint that turns the upper arm
    RightShoulder, RightElbow, RightWrist,
};

// "left ankle", "chest", ... for messages.
const char* joint_role_name(JointRole role);
// The names a joint of this role goes by, the CMU name first.
const std::vector<std::string>& joint_aliases(JointRole role);

// The index of the first joint named by one of the role's aliases, or -1.
int find_joint(const Skeleton& skeleton, JointRole role);
// The same, or throws duet::Error: "no left ankle joint in the <who>'s skeleton (expected one
// of: LeftFoot, LeftAnkle, ...; did you mean ...?)".
int require_joint(const Skeleton& skeleton, JointRole role, std::string_view who = "");

} // namespace duet
