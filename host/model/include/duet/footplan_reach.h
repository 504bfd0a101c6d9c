// Held hands out of reach (issue 16, item 3): the plan's beats under hand IK whose footprints put
// the two dancers further apart than joined hands can bridge, even with the clavicles leaning
// (plugins/ik/hands.h). stepspace.footplans returns them so that the plan's author is told.
#pragma once

#include "duet/danceplan.h"
#include "duet/footplan.h"

#include <string>
#include <vector>

namespace duet {

struct ReachWarning {
    std::string move;    // the leader's move at those beats
    int first_song_beat = 0;  // 0-based song beats (Lua and messages add 1); one move's beats
    int last_song_beat = 0;   // joined until one is within reach
    double distance = 0; // cm: the largest centre-to-centre distance over those beats
};

// Two built-in arms (53 cm each), the hands' palm offsets and the clavicles' lean: about 130 cm
// between the dancers' centres.
constexpr double kHeldReach = 130;

// The beats with a step under IK (either dancer's) where the dancers' centres (the midpoints of
// their two feet at the touch-down) are more than `reach` cm apart.
std::vector<ReachWarning> held_out_of_reach(const DancePlan& plan, const Footplan& footplan, double reach = kHeldReach);

} // namespace duet
