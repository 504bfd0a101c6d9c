// Clips sampled for synthesis, mirrored on demand (example_clip.h).
#include "example_clip.h"

#include "contacts.h"

#include <algorithm>
#include <cctype>

namespace duet::stepspace {

std::string mirror_name(const std::string& n) {
    auto swap_prefix = [&](const char* a, const char* b, size_t len) -> std::string {
        // "L" / "R" only count as a side when a capital letter follows (LThumb, not Lips).
        if (n.compare(0, len, a) != 0) return "";
        if (len == 1 && (n.size() < 2 || !std::isupper((unsigned char)n[1]))) return "";
        return b + n.substr(len);
    };
    for (auto [a, b, len] : {std::tuple{"Left", "Right", 4}, {"Right", "Left", 5}, {"L", "R", 1}, {"R", "L", 1}})
        if (std::string m = swap_prefix(a, b, size_t(len)); !m.empty()) return m;
    return n;
}

ExampleClip::ExampleClip(std::shared_ptr<const Motion> motion, const Skeleton& output) : motion_(std::move(motion)) {
    const Skeleton& sk = motion_->skeleton;
    source_.resize(size_t(output.size()));
    mirror_source_.resize(size_t(output.size()));
    for (int j = 0; j < output.size(); ++j) {
        const std::string& name = output.joints[size_t(j)].name;
        source_[size_t(j)] = sk.find(name);
        int m = sk.find(mirror_name(name));
        mirror_source_[size_t(j)] = m >= 0 ? m : source_[size_t(j)];
    }
    root_offset_ = sk.joints.empty() ? glm::dvec3(0.0) : sk.joints[0].offset;
    // The lateral axis: right hip to left hip in the rest pose (all rotations identity).
    LocalPose rest;
    rest.rotations.assign(size_t(sk.size()), glm::dquat(1, 0, 0, 0));
    const WorldPose w = forward_kinematics(sk, rest);
    const FootJoints l = find_foot_joints(sk, Foot::Left), r = find_foot_joints(sk, Foot::Right);
    glm::dvec3 side = w.positions[size_t(l.hip)] - w.positions[size_t(r.hip)];
    side.y = 0;
    if (glm::length(side) > 1e-9) lateral_ = glm::normalize(side);
    scratch_.rotations.resize(size_t(sk.size()));
}

void ExampleClip::sample(double time, bool mirrored, LocalPose& out) const {
    // Interpolate in the clip (Motion::local_pose), then map joints (and mirror).
    const Motion& m = *motion_;
    const int n = m.frames();
    const size_t nj = size_t(m.joints());
    double f = (m.frame_time > 0 && n > 1) ? time / m.frame_time : 0;
    if (!(f > 0)) f = 0;
    if (f > n - 1) f = n - 1;
    const int f0 = int(f);
    const int f1 = std::min(f0 + 1, n - 1);
    const double a = f - f0;
    scratch_.root = glm::mix(m.root_positions[size_t(f0)], m.root_positions[size_t(f1)], a);
    for (size_t j = 0; j < nj; ++j) {
        glm::dquat q0 = m.rotations[size_t(f0) * nj + j], q1 = m.rotations[size_t(f1) * nj + j];
        if (glm::dot(q0, q1) < 0) q1 = -q1;
        scratch_.rotations[j] = a > 0 ? glm::normalize(glm::slerp(q0, q1, a)) : q0;
    }
    out.rotations.resize(source_.size());
    const std::vector<int>& src = mirrored ? mirror_source_ : source_;
    for (size_t j = 0; j < src.size(); ++j) {
        const glm::dquat q = src[j] >= 0 ? scratch_.rotations[size_t(src[j])] : glm::dquat(1, 0, 0, 0);
        if (!mirrored) {
            out.rotations[j] = q;
        } else {
            const glm::dvec3 v(q.x, q.y, q.z);
            const glm::dvec3 mv = 2.0 * glm::dot(lateral_, v) * lateral_ - v;
            out.rotations[j] = glm::dquat(q.w, mv.x, mv.y, mv.z);
        }
    }
    if (!mirrored) {
        out.root = scratch_.root;
    } else {
        const glm::dvec3 p = scratch_.root + root_offset_;
        out.root = p - 2.0 * glm::dot(lateral_, p) * lateral_ - root_offset_;
    }
}

int ExampleClip::rest_onset(int frame, Foot foot, int max_back, int max_forward) const {
    const Motion& m = *motion_;
    const int n = m.frames();
    const FootJoints j = find_foot_joints(m.skeleton, foot);
    auto points = [&](int f) {
        const WorldPose w = m.world_pose(std::clamp(f, 0, n - 1));
        const glm::dvec3 toe = j.toe >= 0 ? w.positions[size_t(j.toe)] : end_site_position(m.skeleton, w, j.ankle);
        return std::pair{w.positions[size_t(j.ankle)], toe};
    };
    auto near = [](const std::pair<glm::dvec3, glm::dvec3>& a, const std::pair<glm::dvec3, glm::dvec3>& b) {
        return glm::length(a.first - b.first) <= 0.05 && glm::length(a.second - b.second) <= 0.05;
    };
    // Where the foot stands: two frames after `frame`, or (a foot still coming down there) the
    // first later frame it holds for a frame, at most `max_forward` frames on.
    int ref = std::min(frame + 2, n - 1);
    while (ref < std::min(frame + 2 + max_forward, n - 1) && !near(points(ref), points(ref + 1))) ++ref;
    const auto rest = points(ref);
    if (!near(points(ref), points(ref + 1))) return frame;  // never at rest: as detected
    int f = frame;
    while (f < ref && !near(points(f), rest)) ++f;
    if (f > frame) return f;  // detected early: the foot comes to rest later
    for (int back = 0; back < max_back && f > 0; ++back) {
        if (!near(points(f - 1), rest)) break;
        --f;
    }
    return f;
}

FootPlacement ExampleClip::placement(const FootPlacement& p, bool mirrored) const {
    if (!mirrored) return p;
    const glm::dvec3 pos(p.x, 0, p.z);
    const glm::dvec3 mp = pos - 2.0 * glm::dot(lateral_, pos) * lateral_;
    const glm::dvec3 d = direction_of_yaw(p.yaw);
    const glm::dvec3 md = d - 2.0 * glm::dot(lateral_, d) * lateral_;
    return {mp.x, mp.z, yaw_of(md)};
}

} // namespace duet::stepspace
