// footprints.cpp: a footplan's touch-downs as footprints on the floor.
#include "footprints.h"

#include <algorithm>

namespace duet::viewer {

Footprints footprints_from_footplan(const Footplan& plan) {
    Footprints out;
    const DancerFootplan* dancers[2] = {&plan.leader, &plan.partner};
    for (int d = 0; d < 2; ++d) {
        for (Foot foot : {Foot::Left, Foot::Right}) {
            const FootPlacement& f = foot == Foot::Left ? dancers[d]->left : dancers[d]->right;
            out.stance.push_back({Dancer(d), foot, f.x, f.z, f.yaw, -1, 0, ""});
        }
    }
    for (int d = 0; d < 2; ++d)
        for (const Footstep& s : dancers[d]->steps)
            out.steps.push_back({Dancer(d), s.foot, s.f1.x, s.f1.z, s.f1.yaw, s.beat, s.touch_down, s.move});
    // In time order across both dancers, leader first at equal times, as from a plan.
    std::stable_sort(out.steps.begin(), out.steps.end(), [](const Footprint& a, const Footprint& b) {
        return a.time < b.time || (a.time == b.time && int(a.dancer) < int(b.dancer));
    });
    return out;
}

Footprints footprints_of(const DancePlan& plan, const Song* song, const FootplanOptions& options) {
    const Song none;
    return footprints_from_footplan(make_footplans(plan, song ? *song : none, options).footplan);
}

} // namespace duet::viewer
