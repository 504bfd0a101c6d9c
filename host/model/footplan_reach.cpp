// Held hands out of reach (duet/footplan_reach.h).
#include "duet/footplan_reach.h"

#include "duet/error.h"

#include <cmath>
#include <map>

namespace duet {

namespace {

// Each touch-down's dancer centre (between the two feet), by 0-based song beat.
std::map<int, std::pair<double, double>> centres(const DancerFootplan& fp) {
    std::map<int, std::pair<double, double>> out;
    for (const Footstep& s : fp.steps)
        if (s.beat >= 0) out[s.beat] = {0.5 * (s.f1.x + s.sup.x), 0.5 * (s.f1.z + s.sup.z)};
    return out;
}

} // namespace

std::vector<ReachWarning> held_out_of_reach(const DancePlan& plan, const Footplan& footplan, double reach) {
    if (!(reach > 0 && reach < 1e6))
        throw Error("footplans: reach " + std::to_string(reach) + " (expected a positive distance in cm)");
    std::vector<ReachWarning> out;
    const auto leader = centres(footplan.leader), partner = centres(footplan.partner);
    bool open = false;  // the last warning may grow (no beat within reach since; beats without a step do not count)
    for (const PlanBeat& b : plan.beats) {
        bool held = (b.leader && b.leader->ik.on()) || (b.partner && b.partner->ik.on());
        auto l = leader.find(b.song_beat), p = partner.find(b.song_beat);
        if (l == leader.end() || p == partner.end()) continue;
        double d = std::hypot(l->second.first - p->second.first, l->second.second - p->second.second);
        std::string move = b.leader ? b.leader->move : std::string();
        if (!held || !(d > reach)) {
            open = false;
            continue;
        }
        if (open && out.back().move == move) {
            out.back().last_song_beat = b.song_beat;
            out.back().distance = std::max(out.back().distance, d);
        } else {
            out.push_back({move, b.song_beat, b.song_beat, d});
            open = true;
        }
    }
    return out;
}

} // namespace duet
