// The built-in skeleton (duet/builtin_skeleton.h).
#include "duet/builtin_skeleton.h"

#include <string>

namespace duet {

Skeleton builtin_skeleton() {
    Skeleton s;
    auto add = [&](const char* name, const char* parent, glm::dvec3 offset, glm::dvec3 end = glm::dvec3(0.0), bool has_end = false) {
        Joint j;
        j.name = name;
        j.parent = parent ? s.find(parent) : -1;
        j.offset = offset;
        j.channels = {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation};
        j.has_end_site = has_end;
        j.end_site = end;
        s.joints.push_back(j);
    };
    add("Hips", nullptr, {0, 0, 0});
    s.joints[0].channels = {Channel::Xposition, Channel::Yposition, Channel::Zposition, Channel::Zrotation, Channel::Yrotation, Channel::Xrotation};
    for (int side = 0; side < 2; ++side) {
        const double sx = side == 0 ? 1 : -1;  // left is +X in the rest pose
        const std::string L = side == 0 ? "Left" : "Right", H = side == 0 ? "LHipJoint" : "RHipJoint";
        add(H.c_str(), "Hips", {0, 0, 0});
        add((L + "UpLeg").c_str(), H.c_str(), {sx * builtin::kHipSide, -builtin::kHipDrop, 0});
        add((L + "Leg").c_str(), (L + "UpLeg").c_str(), {0, -builtin::kThigh, 0});
        add((L + "Foot").c_str(), (L + "Leg").c_str(), {0, -builtin::kShin, 0});
        add((L + "ToeBase").c_str(), (L + "Foot").c_str(), {0, -5, 12}, {0, 0, 5}, true);
    }
    add("LowerBack", "Hips", {0, 0, 0});
    add("Spine", "LowerBack", {0, 12, 0});
    add("Spine1", "Spine", {0, 12, 0});
    add("Neck", "Spine1", {0, 12, 0});
    add("Neck1", "Neck", {0, 9, 0});
    add("Head", "Neck1", {0, 9, 0}, {0, 10, 0}, true);
    for (int side = 0; side < 2; ++side) {
        const double sx = side == 0 ? 1 : -1;
        const std::string L = side == 0 ? "Left" : "Right", T = side == 0 ? "LThumb" : "RThumb";
        add((L + "Shoulder").c_str(), "Spine1", {0, 12, 0});
        add((L + "Arm").c_str(), (L + "Shoulder").c_str(), {sx * 17, 3, 0});
        add((L + "ForeArm").c_str(), (L + "Arm").c_str(), {sx * 28, 0, 0});
        add((L + "Hand").c_str(), (L + "ForeArm").c_str(), {sx * 25, 0, 0});
        add((L + "FingerBase").c_str(), (L + "Hand").c_str(), {sx * 5, 0, 0});
        add((L + "HandIndex1").c_str(), (L + "FingerBase").c_str(), {sx * 4, 0, 0}, {sx * 4, 0, 0}, true);
        add(T.c_str(), (L + "Hand").c_str(), {sx * 2, 0, 3}, {sx * 3, 0, 3}, true);
    }
    return s;
}

} // namespace duet
