// mannequin.cpp: the in-memory test figure.
#include "mannequin.h"

#include <cmath>
#include <numbers>

namespace duet::viewer {

Skeleton mannequin_skeleton() {
    Skeleton s;
    auto add = [&](const char* name, const char* parent, glm::dvec3 offset) {
        Joint j;
        j.name = name;
        j.parent = parent ? s.find(parent) : -1;
        j.offset = offset;
        j.channels = {Channel::Zrotation, Channel::Yrotation, Channel::Xrotation};
        if (!parent) j.channels.insert(j.channels.begin(), {Channel::Xposition, Channel::Yposition, Channel::Zposition});
        s.joints.push_back(j);
    };
    // Facing +X: left is -Z. Legs hang 92 cm below the hips, which stand at 95 cm.
    add("Hips", nullptr, {0, 0, 0});
    add("LeftUpLeg", "Hips", {0, -6, -9});
    add("LeftLeg", "LeftUpLeg", {0, -43, 0});
    add("LeftFoot", "LeftLeg", {0, -42, 0});
    add("LeftToeBase", "LeftFoot", {14, -4, 0});
    add("RightUpLeg", "Hips", {0, -6, 9});
    add("RightLeg", "RightUpLeg", {0, -43, 0});
    add("RightFoot", "RightLeg", {0, -42, 0});
    add("RightToeBase", "RightFoot", {14, -4, 0});
    add("LowerBack", "Hips", {0, 8, 0});
    add("Spine", "LowerBack", {0, 15, 0});
    add("Spine1", "Spine", {0, 18, 0});
    add("Neck", "Spine1", {0, 10, 0});
    add("Head", "Neck", {0, 10, 0});
    add("LeftArm", "Spine1", {0, 6, -19});
    add("LeftForeArm", "LeftArm", {0, -28, 0});
    add("LeftHand", "LeftForeArm", {0, -25, 0});
    add("RightArm", "Spine1", {0, 6, 19});
    add("RightForeArm", "RightArm", {0, -28, 0});
    add("RightHand", "RightForeArm", {0, -25, 0});
    for (Joint& j : s.joints) {
        if (j.name == "Head") j.has_end_site = true, j.end_site = {0, 18, 0};
        if (j.name.find("Toe") != std::string::npos) j.has_end_site = true, j.end_site = {6, 0, 0};
        if (j.name.find("Hand") != std::string::npos) j.has_end_site = true, j.end_site = {0, -8, 0};
    }
    return s;
}

Motion mannequin_motion(double x, double z, double yaw, double seconds, double fps, double period) {
    Motion m;
    m.skeleton = mannequin_skeleton();
    m.frame_time = 1.0 / fps;
    m.resize(int(std::floor(seconds * fps + 1e-9)) + 1);
    int arm_l = m.skeleton.index("LeftArm"), arm_r = m.skeleton.index("RightArm");
    int fore_l = m.skeleton.index("LeftForeArm"), fore_r = m.skeleton.index("RightForeArm");
    const glm::dvec3 up(0, 1, 0), side(0, 0, 1);
    for (int f = 0; f < m.frames(); ++f) {
        double t = f * m.frame_time;
        double phase = period > 0 ? std::sin(2 * std::numbers::pi * t / period) : 0.0;
        m.root_positions[size_t(f)] = {x, 95.0 + 1.5 * phase, z};
        m.rotation(f, 0) = glm::angleAxis(yaw + 0.08 * phase, up);
        // Arms raised forward towards a partner, so hands can be joined in front of the body.
        glm::dquat raise = glm::angleAxis(1.0 + 0.15 * phase, side);
        m.rotation(f, arm_l) = raise;
        m.rotation(f, arm_r) = raise;
        m.rotation(f, fore_l) = glm::angleAxis(0.5, side);
        m.rotation(f, fore_r) = glm::angleAxis(0.5, side);
    }
    return m;
}

} // namespace duet::viewer
