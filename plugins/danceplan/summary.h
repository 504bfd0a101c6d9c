// summary.h: what a plan holds, in numbers (plan:summary).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "duet/danceplan.h"

namespace duet::danceplan {

struct MoveUse {
    std::string move;
    int count = 0;  // how many times the move is danced (not beats)
};

struct PlanSummary {
    int moves = 0;               // leader moves counted
    int beats = 0;               // beats in the plan
    int still_beats = 0;         // song beats left still after the last move
    int song_beats = 0;          // last beat + still beats
    double duration = 0;         // seconds from the song's start to the end of the last planned beat
    std::optional<uint64_t> seed;
    std::optional<std::string> song;
    std::vector<MoveUse> leader_moves;   // by first appearance
    std::vector<MoveUse> partner_moves;
    std::vector<std::string> warnings;
};

PlanSummary summarize(const DancePlan& plan);

} // namespace duet::danceplan
