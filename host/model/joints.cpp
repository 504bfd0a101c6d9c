// The joint-role alias table (duet/joints.h).
#include "duet/joints.h"

#include "duet/error.h"

namespace duet {

namespace {

struct RoleNames {
    const char* name;
    std::vector<std::string> aliases;
};

// In JointRole order. CMU first; then common names of other exporters (Mixamo-like "LeftHip",
// short "LHip", lower-case "l_hip"). "LeftShoulder" is not a shoulder alias: in the CMU
// skeletons it is the clavicle, above the joint that turns the upper arm (LeftArm).
const std::vector<RoleNames>& table() {
    static const std::vector<RoleNames> t = {
        {"hips", {"Hips", "Pelvis", "hips", "pelvis"}},
        {"left thigh", {"LeftUpLeg", "LeftHip", "LeftThigh", "LHip", "l_hip"}},
        {"left knee", {"LeftLeg", "LeftKnee", "LKnee", "l_knee"}},
        {"left ankle", {"LeftFoot", "LeftAnkle", "LAnkle", "l_ankle"}},
        {"left toe", {"LeftToeBase", "LeftToe", "LToe", "l_toe"}},
        {"right thigh", {"RightUpLeg", "RightHip", "RightThigh", "RHip", "r_hip"}},
        {"right knee", {"RightLeg", "RightKnee", "RKnee", "r_knee"}},
        {"right ankle", {"RightFoot", "RightAnkle", "RAnkle", "r_ankle"}},
        {"right toe", {"RightToeBase", "RightToe", "RToe", "r_toe"}},
        {"spine", {"Spine", "spine"}},
        {"chest", {"Spine1", "Chest", "Spine2", "chest", "spine1"}},
        {"neck", {"Neck", "Neck1", "neck"}},
        {"upper neck", {"Neck1", "Neck2", "neck1"}},
        {"head", {"Head", "head"}},
        {"left shoulder", {"LeftArm", "LeftUpperArm", "LUpperArm", "l_shoulder"}},
        {"left elbow", {"LeftForeArm", "LeftElbow", "LeftLowerArm", "LElbow", "l_elbow"}},
        {"left wrist", {"LeftHand", "LeftWrist", "LHand", "l_wrist"}},
        {"right shoulder", {"RightArm", "RightUpperArm", "RUpperArm", "r_shoulder"}},
        {"right elbow", {"RightForeArm", "RightElbow", "RightLowerArm", "RElbow", "r_elbow"}},
        {"right wrist", {"RightHand", "RightWrist", "RHand", "r_wrist"}},
    };
    return t;
}

} // namespace

const char* joint_role_name(JointRole role) { return table()[size_t(role)].name; }

const std::vector<std::string>& joint_aliases(JointRole role) { return table()[size_t(role)].aliases; }

int find_joint(const Skeleton& s, JointRole role) {
    for (const std::string& n : joint_aliases(role))
        if (int j = s.find(n); j >= 0) return j;
    return -1;
}

int require_joint(const Skeleton& s, JointRole role, std::string_view who) {
    const int j = find_joint(s, role);
    if (j >= 0) return j;
    const std::vector<std::string>& names = joint_aliases(role);
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    const std::string whose = who.empty() ? "the skeleton" : "the " + std::string(who) + "'s skeleton";
    throw Error("no " + std::string(joint_role_name(role)) + " joint in " + whose + " (expected one of: " + list + ")" +
                did_you_mean(names.front(), s.names()));
}

} // namespace duet
