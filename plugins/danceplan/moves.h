// moves.h: the moves file (<MoveDetails>, thesis 3.3): each move's steps, sizes and hand IK.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "duet/danceplan.h"
#include "problem.h"

namespace duet::danceplan {

// Longest move accepted, in beats.
constexpr int kMaxMoveBeats = 4096;

struct MoveStep {
    int foot = kFootNone;
    int dir_x = 0, dir_z = 0;          // each -1, 0 or 1
    double rot = 0;                    // degrees, (-180, 180]
    int beat = 1;                      // 1..Beats of its move
    bool half = false;                 // on the "and" after `beat` (Beat="4.5"), before Beats
    std::optional<double> override_x;  // <Override X>: replaces SizeX for this step
    std::optional<double> override_z;
    IKState ik;                        // <IK>, or IKHand::None without one
    int line = 0;
};

enum class MoveGroup { Leader, Partner, Both };
const char* group_name(MoveGroup g);

struct Move {
    std::string type;
    MoveGroup group = MoveGroup::Leader;
    double size_x = 0, size_z = 0;
    int beats = 1;
    std::vector<MoveStep> steps;    // strictly increasing beats, the last one on `beats`
    std::vector<int> step_at_beat;  // index into steps for beats 1..beats (slot 0 unused), -1: none
    std::vector<int> and_at_beat;   // the same for the half beats after beats 1..beats-1
    int line = 0;

    // The step on a 1-based beat of the move, or nullptr when the move has none there.
    const MoveStep* step(int beat) const {
        if (beat < 1 || beat > beats || step_at_beat[beat] < 0) return nullptr;
        return &steps[step_at_beat[beat]];
    }
    // The step on the "and" after a 1-based beat, or nullptr.
    const MoveStep* and_step(int beat) const {
        if (beat < 1 || beat >= beats || and_at_beat[beat] < 0) return nullptr;
        return &steps[and_at_beat[beat]];
    }
    bool for_leader() const { return group != MoveGroup::Partner; }
    bool for_partner() const { return group != MoveGroup::Leader; }
};

// The plan step a move's step becomes: coordinates multiplied out, IK copied. A beat of the
// move without a <Step> is a null step (Foot 2) of the same move.
PlanStep resolve_step(const Move& move, int beat);
// The plan step on the "and" after `beat`, when the move has one there (no null steps on halves).
std::optional<PlanStep> resolve_and_step(const Move& move, int beat);

struct MoveSet {
    std::string path;
    std::vector<Move> moves;                 // in file order
    std::map<std::string, int, std::less<>> by_type;
    std::vector<Problem> problems;           // warnings found while reading (counts)

    const Move* find(std::string_view type) const;
    const Move* leader(std::string_view type) const;   // Leader or Both group
    const Move* partner(std::string_view type) const;  // Partner or Both group
    std::vector<std::string> leader_names() const;
    std::vector<std::string> partner_names() const;
};

// Reads a moves file from its bytes; `path` names it in messages. Throws duet::Error on the
// first thing that is not a valid moves file (Dir outside {-1,0,1}, Foot outside {0,1,2}, Rot
// outside (-180,180], steps that do not fit Beats, duplicate types, ...). Count attributes that
// disagree with the content become warnings in MoveSet::problems.
MoveSet load_moves(std::string_view bytes, const std::string& path);

} // namespace duet::danceplan
