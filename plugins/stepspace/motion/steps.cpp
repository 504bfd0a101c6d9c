// Step extraction (steps.h).
#include "steps.h"

#include <algorithm>
#include <cmath>

namespace duet::stepspace {

std::array<double, StepParams::size> StepParams::array() const {
    return {f0x, f0z, f0yaw, f1x, f1z, f1yaw, stance_before, swing, stance_after, root_yaw};
}

StepParams StepParams::from_array(const std::array<double, size>& a) {
    StepParams p;
    p.f0x = a[0], p.f0z = a[1], p.f0yaw = a[2], p.f1x = a[3], p.f1z = a[4], p.f1yaw = a[5];
    p.stance_before = a[6], p.swing = a[7], p.stance_after = a[8], p.root_yaw = a[9];
    return p;
}

FootPlacement placement_of(const Contact& c) { return {c.position.x, c.position.z, c.yaw}; }

double pelvis_yaw(const Skeleton& skeleton, const WorldPose& pose) {
    const int l = find_foot_joints(skeleton, Foot::Left).hip, r = find_foot_joints(skeleton, Foot::Right).hip;
    const glm::dvec3 left = pose.positions[size_t(l)] - pose.positions[size_t(r)];
    return yaw_of(glm::cross(left, glm::dvec3(0, 1, 0)));
}

StepExtraction extract_steps(const Motion& m, const std::vector<Contact>& contacts, int clip) {
    StepExtraction out;
    std::vector<const Contact*> by_foot[2];
    for (const Contact& c : contacts) by_foot[int(c.foot)].push_back(&c);
    const double dt = m.frame_time;
    for (int side = 0; side < 2; ++side) {
        const auto& mine = by_foot[side];
        const auto& other = by_foot[1 - side];
        for (size_t i = 0; i + 1 < mine.size(); ++i) {
            const Contact& before = *mine[i];
            const Contact& after = *mine[i + 1];
            const int lift = before.last + 1, touch = after.first;
            // The support: the other foot's contact overlapping most of the swing.
            const Contact* sup = nullptr;
            int best = 0;
            for (const Contact* c : other) {
                int overlap = std::min(c->last, touch) - std::max(c->first, lift) + 1;
                if (overlap > best) { best = overlap; sup = c; }
            }
            if (!sup || 2 * best < touch - lift + 1) { ++out.rejected; continue; }
            Step s;
            s.foot = Foot(side);
            s.clip = clip;
            s.lift_off = lift;
            s.touch_down = touch;
            s.start = std::max(before.first, sup->first);
            s.end = std::max(touch, std::min(after.last, sup->last));
            s.start = std::min(s.start, lift);
            s.sup = placement_of(*sup);
            s.f0 = placement_of(before);
            s.f1 = placement_of(after);
            const FootPlacement a = relative_to(s.sup, s.f0), b = relative_to(s.sup, s.f1);
            StepParams& p = s.params;
            p.f0x = a.x, p.f0z = a.z, p.f0yaw = a.yaw;
            p.f1x = b.x, p.f1z = b.z, p.f1yaw = b.yaw;
            p.stance_before = (lift - s.start) * dt;
            p.swing = (touch - lift) * dt;
            p.stance_after = (s.end - touch) * dt;
            p.root_yaw = wrap_angle(pelvis_yaw(m.skeleton, m.world_pose(touch)) - s.sup.yaw);
            out.steps.push_back(s);
        }
    }
    std::sort(out.steps.begin(), out.steps.end(), [](const Step& a, const Step& b) {
        return a.lift_off != b.lift_off ? a.lift_off < b.lift_off : int(a.foot) < int(b.foot);
    });
    return out;
}

Step mirrored(const Step& s) {
    Step m = s;
    m.foot = other_foot(s.foot);
    m.mirrored = !s.mirrored;
    StepParams& p = m.params;
    p.f0z = -p.f0z, p.f0yaw = wrap_angle(-p.f0yaw);
    p.f1z = -p.f1z, p.f1yaw = wrap_angle(-p.f1yaw);
    p.root_yaw = wrap_angle(-p.root_yaw);
    return m;
}

} // namespace duet::stepspace
