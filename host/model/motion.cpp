// Skeleton look-ups, frame access, interpolation and forward kinematics (duet/motion.h).
#include "duet/motion.h"

#include "duet/error.h"

#include <algorithm>
#include <cmath>

namespace duet {

const char* channel_name(Channel c) {
    switch (c) {
    case Channel::Xposition: return "Xposition";
    case Channel::Yposition: return "Yposition";
    case Channel::Zposition: return "Zposition";
    case Channel::Xrotation: return "Xrotation";
    case Channel::Yrotation: return "Yrotation";
    case Channel::Zrotation: return "Zrotation";
    }
    return "?";
}

int Skeleton::find(std::string_view name) const {
    for (size_t i = 0; i < joints.size(); ++i)
        if (joints[i].name == name) return int(i);
    return -1;
}

int Skeleton::index(std::string_view name) const {
    int i = find(name);
    if (i < 0) throw Error("no joint named '" + std::string(name) + "'" + did_you_mean(name, names()));
    return i;
}

std::vector<std::string> Skeleton::names() const {
    std::vector<std::string> out;
    out.reserve(joints.size());
    for (const Joint& j : joints) out.push_back(j.name);
    return out;
}

int Skeleton::channel_count() const {
    int n = 0;
    for (const Joint& j : joints) n += int(j.channels.size());
    return n;
}

void Motion::resize(int n) {
    n = std::max(n, 0);
    root_positions.resize(size_t(n), glm::dvec3(0.0));
    rotations.resize(size_t(n) * size_t(joints()), glm::dquat(1, 0, 0, 0));
}

LocalPose Motion::local_pose(int frame) const {
    LocalPose pose;
    if (frames() == 0) {
        pose.rotations.assign(size_t(joints()), glm::dquat(1, 0, 0, 0));
        return pose;
    }
    frame = std::clamp(frame, 0, frames() - 1);
    pose.root = root_positions[size_t(frame)];
    auto first = rotations.begin() + std::ptrdiff_t(size_t(frame) * joints());
    pose.rotations.assign(first, first + joints());
    return pose;
}

glm::dquat slerp_short(glm::dquat a, glm::dquat b, double t) {
    if (glm::dot(a, b) < 0) b = -b;
    return glm::normalize(glm::slerp(a, b, t));
}

LocalPose Motion::local_pose(double time) const {
    if (frames() < 2 || !(frame_time > 0)) return local_pose(0);
    double f = time / frame_time;
    if (!(f > 0)) return local_pose(0);  // also catches NaN
    if (f >= frames() - 1) return local_pose(frames() - 1);
    int f0 = int(std::floor(f));
    double a = f - f0;
    LocalPose pose = local_pose(f0);
    if (a <= 0) return pose;
    const int f1 = f0 + 1;
    pose.root = glm::mix(pose.root, root_positions[size_t(f1)], a);
    for (int j = 0; j < joints(); ++j) pose.rotations[size_t(j)] = slerp_short(pose.rotations[size_t(j)], rotation(f1, j), a);
    return pose;
}

WorldPose Motion::world_pose(int frame) const { return forward_kinematics(skeleton, local_pose(frame)); }
WorldPose Motion::world_pose(double time) const { return forward_kinematics(skeleton, local_pose(time)); }

WorldPose forward_kinematics(const Skeleton& skeleton, const LocalPose& pose) {
    const size_t n = skeleton.joints.size();
    WorldPose world;
    world.positions.resize(n);
    world.orientations.resize(n);
    for (size_t j = 0; j < n; ++j) {
        const Joint& joint = skeleton.joints[j];
        const glm::dquat local = j < pose.rotations.size() ? pose.rotations[j] : glm::dquat(1, 0, 0, 0);
        if (joint.parent < 0) {
            world.positions[j] = joint.offset + pose.root;
            world.orientations[j] = local;
        } else {
            const size_t p = size_t(joint.parent);
            world.positions[j] = world.positions[p] + world.orientations[p] * joint.offset;
            world.orientations[j] = world.orientations[p] * local;
        }
    }
    return world;
}

glm::dvec3 end_site_position(const Skeleton& skeleton, const WorldPose& pose, int joint) {
    const Joint& j = skeleton.joints[size_t(joint)];
    glm::dvec3 p = pose.positions[size_t(joint)];
    return j.has_end_site ? p + pose.orientations[size_t(joint)] * j.end_site : p;
}

double yaw_of(const glm::dvec3& d) {
    if (d.x == 0 && d.z == 0) return 0;
    return std::atan2(-d.z, d.x);
}

glm::dvec3 direction_of_yaw(double yaw) { return {std::cos(yaw), 0.0, -std::sin(yaw)}; }

double wrap_angle(double a) {
    if (!std::isfinite(a)) return a;
    a = std::remainder(a, 2 * M_PI);  // [-π, π]
    if (a <= -M_PI) a += 2 * M_PI;
    return a;
}

} // namespace duet
