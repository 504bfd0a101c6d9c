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

// Beats are 0-based here, like every beat inside the types (duet/danceplan.h): a step's
// `beat_in_move` is the file's Beat - 1, as in PlanStep. Only moves.cpp reads the file's numbers,
// and messages quote them through move_beat() / beat_attribute().
struct MoveStep {
    int foot = kFootNone;
    int dir_x = 0, dir_z = 0;          // each -1, 0 or 1
    double rot = 0;                    // degrees, (-180, 180]
    int beat_in_move = 0;              // 0-based beat of its move, 0..beats-1 (the file's Beat - 1)
    bool half = false;                 // on the "and" after `beat_in_move` (Beat="4.5": 3), before the last beat
    std::optional<double> override_x;  // <Override X>: replaces SizeX for this step
    std::optional<double> override_z;
    IKState ik;                        // <IK>, or IKHand::None without one
    int line = 0;
};

// The whole part of the step's Beat attribute: 4 for Beat="4" and for Beat="4.5".
inline int move_beat(const MoveStep& s) { return s.beat_in_move + 1; }
// The step's Beat attribute as written: "4", or "4.5" on the "and".
std::string beat_attribute(const MoveStep& s);

enum class MoveGroup { Leader, Partner, Both };
const char* group_name(MoveGroup g);

struct Move {
    std::string type;
    MoveGroup group = MoveGroup::Leader;
    double size_x = 0, size_z = 0;
    int beats = 1;
    std::vector<MoveStep> steps;  // strictly increasing beats, the last one on the last beat (beats - 1)
    std::vector<int> step_index;  // index into steps for each beat_in_move 0..beats-1, -1: none
    std::vector<int> and_index;   // the same for the "and" after beats 0..beats-2
    int line = 0;

    // The step on a 0-based beat of the move, or nullptr when the move has none there.
    const MoveStep* step_on(int beat_in_move) const {
        if (beat_in_move < 0 || beat_in_move >= beats || step_index[size_t(beat_in_move)] < 0) return nullptr;
        return &steps[size_t(step_index[size_t(beat_in_move)])];
    }
    // The step on the "and" after a 0-based beat, or nullptr.
    const MoveStep* and_step_after(int beat_in_move) const {
        if (beat_in_move < 0 || beat_in_move >= beats - 1 || and_index[size_t(beat_in_move)] < 0) return nullptr;
        return &steps[size_t(and_index[size_t(beat_in_move)])];
    }
    bool for_leader() const { return group != MoveGroup::Partner; }
    bool for_partner() const { return group != MoveGroup::Leader; }
};

// The plan step a move's step on a 0-based beat becomes: coordinates multiplied out, IK copied,
// the same beat_in_move. A beat of the move without a <Step> is a null step (Foot 2) of the same move.
PlanStep resolve_step_on(const Move& move, int beat_in_move);
// The plan step on the "and" after a 0-based beat, when the move has one there (no null steps on halves).
std::optional<PlanStep> resolve_and_step_after(const Move& move, int beat_in_move);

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
