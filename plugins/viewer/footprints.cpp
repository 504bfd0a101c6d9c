// footprints.cpp: accumulating a danceplan's relative steps into world footprints.
#include "footprints.h"

#include "duet/motion.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace duet::viewer {

void place_in_foot_frame(double sup_x, double sup_z, double sup_yaw, double x, double z, double& out_x, double& out_z) {
    // Forward is (cos θ, -sin θ) on the floor (x, z); right is forward × up = (sin θ, cos θ).
    double c = std::cos(sup_yaw), s = std::sin(sup_yaw);
    out_x = sup_x + x * c + z * s;
    out_z = sup_z - x * s + z * c;
}

namespace {

struct Feet {
    Footprint foot[2];  // indexed by Foot
};

// The neutral stance of a dancer standing at (x, z) facing yaw, feet kStanceHalfWidth to each side.
Feet neutral(Dancer d, double x, double z, double yaw) {
    Feet f;
    for (Foot foot : {Foot::Left, Foot::Right}) {
        Footprint& p = f.foot[int(foot)];
        p.dancer = d;
        p.foot = foot;
        p.yaw = yaw;
        double side = foot == Foot::Left ? -kStanceHalfWidth : kStanceHalfWidth;  // left is -Z in the own frame
        place_in_foot_frame(x, z, yaw, 0, side, p.x, p.z);
    }
    return f;
}

// Moves the active foot of `feet` by one plan step; returns the new footprint.
Footprint step(Feet& feet, Dancer d, const PlanStep& s, const PlanBeat& b, double time) {
    Foot active = s.foot == kFootLeft ? Foot::Left : Foot::Right;
    const Footprint& sup = feet.foot[int(other_foot(active))];
    Footprint p;
    p.dancer = d;
    p.foot = active;
    place_in_foot_frame(sup.x, sup.z, sup.yaw, s.x, s.z, p.x, p.z);
    p.yaw = wrap_angle(sup.yaw + s.rot * std::numbers::pi / 180.0);
    p.beat = b.beat;
    p.time = time;
    p.move = s.move;
    p.move_beat = s.move_beat;
    feet.foot[int(active)] = p;
    return p;
}

} // namespace

Footprints footprints_from_plan(const DancePlan& plan) { return footprints_from_plan(plan, {}); }

Footprints footprints_from_plan(const DancePlan& plan, const std::vector<double>& beat_times) {
    Footprints out;
    Feet leader = neutral(Dancer::Leader, 0, 0, 0);
    Feet partner = neutral(Dancer::Partner, kPartnerDistance, 0, std::numbers::pi);
    for (const Feet* f : {&leader, &partner})
        for (const Footprint& p : f->foot) out.stance.push_back(p);
    for (const PlanBeat& b : plan.beats) {
        double t = plan.time_of(b);
        if (b.beat >= 1 && size_t(b.beat) <= beat_times.size()) t = beat_times[size_t(b.beat - 1)];
        if (b.leader && (b.leader->foot == kFootLeft || b.leader->foot == kFootRight))
            out.steps.push_back(step(leader, Dancer::Leader, *b.leader, b, t));
        if (b.partner && (b.partner->foot == kFootLeft || b.partner->foot == kFootRight))
            out.steps.push_back(step(partner, Dancer::Partner, *b.partner, b, t));
    }
    return out;
}

Footprints footprints_from_footplan(const Footplan& plan) {
    Footprints out;
    const DancerFootplan* dancers[2] = {&plan.leader, &plan.partner};
    for (int d = 0; d < 2; ++d) {
        for (Foot foot : {Foot::Left, Foot::Right}) {
            const FootPlacement& f = foot == Foot::Left ? dancers[d]->left : dancers[d]->right;
            out.stance.push_back({Dancer(d), foot, f.x, f.z, f.yaw, 0, 0, "", 0});
        }
    }
    for (int d = 0; d < 2; ++d)
        for (const Footstep& s : dancers[d]->steps)
            out.steps.push_back({Dancer(d), s.foot, s.f1.x, s.f1.z, s.f1.yaw, s.beat + 1, s.touch_down, s.move, 0});
    // In time order across both dancers, leader first at equal times, as from a plan.
    std::stable_sort(out.steps.begin(), out.steps.end(), [](const Footprint& a, const Footprint& b) {
        return a.time < b.time || (a.time == b.time && int(a.dancer) < int(b.dancer));
    });
    return out;
}

} // namespace duet::viewer
