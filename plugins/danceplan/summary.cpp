// summary.cpp: counting what a plan holds.
#include "summary.h"

#include "check.h"

namespace duet::danceplan {

namespace {

// Counts a move once per stretch of consecutive beats that starts it.
void count_use(std::vector<MoveUse>& uses, const std::string& move) {
    for (auto& u : uses)
        if (u.move == move) {
            ++u.count;
            return;
        }
    uses.push_back({move, 1});
}

} // namespace

PlanSummary summarize(const DancePlan& plan) {
    PlanSummary s;
    s.moves = count_moves(plan);
    s.beats = int(plan.beats.size());
    s.still_beats = plan.still_beats.value_or(0);
    s.song_beats = plan.song_beats();
    s.seed = plan.seed;
    s.song = plan.song;
    s.warnings = plan.warnings;
    if (!plan.beats.empty()) s.duration = plan.time_of(plan.beats.back()) + 1.0 / plan.beats_per_second;
    const PlanStep* pl = nullptr;
    const PlanStep* pp = nullptr;
    for (const PlanBeat& b : plan.beats) {
        if (b.leader && (!pl || b.leader->beat_in_move == 0 || b.leader->move != pl->move || b.leader->beat_in_move <= pl->beat_in_move))
            count_use(s.leader_moves, b.leader->move);
        if (b.partner && (!pp || b.partner->beat_in_move == 0 || b.partner->move != pp->move || b.partner->beat_in_move <= pp->beat_in_move))
            count_use(s.partner_moves, b.partner->move);
        pl = b.leader ? &*b.leader : nullptr;
        pp = b.partner ? &*b.partner : nullptr;
    }
    return s;
}

} // namespace duet::danceplan
