// plan_properties.h: the properties every generated plan must have, checked independently of
// the generator's own code (coordinates recomputed from the moves file, transitions from the
// rules' text).
#pragma once

#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "duet/danceplan.h"
#include "moves.h"
#include "rules.h"

namespace dptest {
using namespace duet;
using namespace duet::danceplan;

// The leader moves of a plan, one entry per danced move: (move, partner move).
struct DancedMove {
    std::string leader, partner;
    int first_beat = 0;
};

inline std::vector<DancedMove> danced_moves(const DancePlan& p) {
    std::vector<DancedMove> out;
    for (const PlanBeat& b : p.beats)
        if (b.leader && b.leader->beat_in_move == 0) out.push_back({b.leader->move, b.partner ? b.partner->move : "", dance_beat(b)});
    return out;
}

// A combination's moves with their repetitions, by name.
inline std::vector<std::string> expanded(const Combo& c) {
    std::vector<std::string> seq;
    for (const ComboMove& m : c.moves)
        for (int t = 0; t < m.times; ++t) seq.push_back(m.type);
    return seq;
}

inline bool usable(const Rules& r, const Combo& c) {
    for (const ComboMove& m : c.moves)
        if (!r.find(m.type) || !r.find(m.type)->active) return false;
    return true;
}

// Checks every property; `song_beats` is the song's length.
inline void check_plan_properties(const DancePlan& p, const Rules& r, const MoveSet& m, int song_beats) {
    // One leader step on every beat from 1, at most one partner step; the beats cover the song.
    for (size_t i = 0; i < p.beats.size(); ++i) {
        REQUIRE(p.beats[i].song_beat == int(i));
        REQUIRE(p.beats[i].leader);
    }
    REQUIRE(p.still_beats);
    REQUIRE(int(p.beats.size()) + *p.still_beats == song_beats);

    // Each step's coordinates follow the moves file (recomputed here: direction x size).
    for (const PlanBeat& b : p.beats) {
        for (int who = 0; who < 2; ++who) {
            const auto& step = who == 0 ? b.leader : b.partner;
            if (!step) continue;
            const Move* mv = m.find(step->move);
            REQUIRE(mv);
            REQUIRE(move_beat(*step) <= mv->beats);
            const MoveStep* ms = nullptr;
            for (const MoveStep& s : mv->steps)
                if (s.beat_in_move == step->beat_in_move && !s.half) ms = &s;
            if (!ms) {
                REQUIRE(step->foot == kFootNone);
                continue;
            }
            REQUIRE(step->foot == ms->foot);
            REQUIRE(step->x == ms->dir_x * (ms->override_x ? *ms->override_x : mv->size_x));
            REQUIRE(step->z == ms->dir_z * (ms->override_z ? *ms->override_z : mv->size_z));
            REQUIRE(step->rot == ms->rot);
            bool ik_on = who == 1 ? r.find(b.leader->move)->ik : r.find(step->move)->ik;
            REQUIRE(step->ik.hand == (ik_on ? ms->ik.hand : IKHand::None));
        }
        if (b.partner) REQUIRE(b.partner->beat_in_move == b.leader->beat_in_move);
        // The steps on the "and": there exactly where the move has a half-beat step, as written.
        for (int who = 0; who < 2; ++who) {
            const auto& step = who == 0 ? b.leader : b.partner;
            const auto& half = who == 0 ? b.leader_and : b.partner_and;
            if (!step) continue;
            const MoveStep* ms = m.find(step->move)->and_step_after(step->beat_in_move);
            REQUIRE(bool(half) == bool(ms));
            if (!ms) continue;
            REQUIRE(half->foot == ms->foot);
            REQUIRE(half->beat_in_move == step->beat_in_move);
            REQUIRE(half->x == ms->dir_x * (ms->override_x ? *ms->override_x : m.find(step->move)->size_x));
            REQUIRE(half->z == ms->dir_z * (ms->override_z ? *ms->override_z : m.find(step->move)->size_z));
            REQUIRE(half->rot == ms->rot);
        }
    }

    // Moves are whole: within a move, MoveBeat counts 1..Beats and the partner move stays.
    for (size_t i = 1; i < p.beats.size(); ++i) {
        const PlanStep& a = *p.beats[i - 1].leader;
        const PlanStep& b = *p.beats[i].leader;
        if (move_beat(b) == 1) REQUIRE(move_beat(a) == m.find(a.move)->beats);
        else REQUIRE((b.move == a.move && b.beat_in_move == a.beat_in_move + 1));
    }
    if (!p.beats.empty()) REQUIRE(move_beat(*p.beats.back().leader) == m.find(p.beats.back().leader->move)->beats);

    std::vector<DancedMove> moves = danced_moves(p);
    REQUIRE(int(moves.size()) == p.moves);
    for (size_t i = 0; i < moves.size(); ++i) {
        const GraphMove* g = r.find(moves[i].leader);
        REQUIRE(g);
        // Inactive moves never appear.
        REQUIRE(g->active);
        // Each partner move is a Match of its leader move.
        if (!g->matches.empty())
            REQUIRE(std::any_of(g->matches.begin(), g->matches.end(), [&](const NameRef& n) { return n.name == moves[i].partner; }));
        if (i == 0) continue;
        // Each leader move follows an Edge of the one before, or continues/starts a combination.
        const GraphMove* prev = r.find(moves[i - 1].leader);
        bool edge = std::any_of(prev->edges.begin(), prev->edges.end(), [&](const NameRef& n) { return n.name == moves[i].leader; });
        bool combo = false;
        for (const Category& c : r.categories)
            for (const Combo& co : c.combos) {
                if (!usable(r, co)) continue;
                auto seq = expanded(co);
                if (seq.front() == moves[i].leader) combo = true;
                for (size_t k = 1; k < seq.size(); ++k)
                    if (seq[k - 1] == moves[i - 1].leader && seq[k] == moves[i].leader) combo = true;
            }
        REQUIRE((edge || combo));
    }
}

// True when the plan's last moves are the moves of one of the rules' usable Ending combinations.
inline bool ends_with_ending(const DancePlan& p, const Rules& r) {
    int c = r.category("Ending");
    if (c < 0) return false;
    std::vector<DancedMove> moves = danced_moves(p);
    for (const Combo& co : r.categories[size_t(c)].combos) {
        if (!usable(r, co)) continue;
        auto seq = expanded(co);
        if (seq.size() > moves.size()) continue;
        bool same = true;
        for (size_t k = 0; k < seq.size(); ++k) same = same && moves[moves.size() - seq.size() + k].leader == seq[k];
        if (same) return true;
    }
    return false;
}

} // namespace dptest
