// move_end.h: where a move leaves the dancer, and the lint checks that follow from it.
//
// A move is danced from the neutral stance (feet kStanceWidth apart, side by side) and, to chain
// with the next move, must end in one again: the feet side by side and turned the same way, by a
// whole number of quarter turns (0 or 360 for most moves, 180 for a place change: the cross-body
// lead, 90 for a waltz's box turn). The turn is the sum of the steps' Rot along the chain of support feet, so a spin of two
// Rot="-179" steps turns 358 degrees, not the -2 the wrapped yaw would say.
#pragma once

#include <optional>
#include <string>

#include "moves.h"
#include "problem.h"

namespace duet::danceplan {

// The end of a move in the dancer's frame at its start (cm, degrees counter-clockwise, unwrapped).
struct MoveEnd {
    double x = 0, z = 0;          // the stance centre (the middle of the two feet)
    double yaw = 0;               // the mean of the two feet's turns
    double feet_apart_deg = 0;    // how far the two feet's turns differ
};

MoveEnd move_end(const Move& move);

// The end of `move` as the footplans dance it: a move ending turned by a half turn is a place
// change and ends as written; any other move is brought back to where it began (its drift is
// taken out, footplan_convert.h), so it ends at zero.
MoveEnd danced_end(const Move& move);

// Where `next` leaves the dancer when danced from where `start` left him (feet_apart_deg: next's).
MoveEnd then(const MoveEnd& start, const MoveEnd& next);

// A warning when the move does not end in a neutral stance turned by whole quarter turns, e.g.
// "moves.xml:12: <Move Type="Spin">: Spin ends at -350 degrees, not -360 (...)".
std::optional<Problem> turn_problem(const Move& move, const std::string& path);

// Most a foot may turn in one step, degrees. The footplans place each foot turned by its
// wrapped yaw, so a foot turning 270 degrees in one step would be danced as 90 the other way;
// a spin is several steps (a pivot on the ball of the foot is a step with little travel).
constexpr double kMaxStepTurnDegrees = 180;

// A warning for the first step whose foot turns more than kMaxStepTurnDegrees from where it
// stood (its Rot plus the support foot's turn since), e.g. "moves.xml:40: <Move Type="Spin">:
// beat 6: the right foot turns 270 degrees in one step, at most 180 (...)".
std::optional<Problem> step_turn_problem(const Move& move, const std::string& path);

// A warning when danced together, leader move then partner move from the starting face-to-face
// placement (`distance` cm apart), the two do not end face to face `distance` cm apart again;
// `where` names the <Match> ("rules.xml:40: <Match Type="X_P"> of X"). Only a half turn's end is
// kept by the footplans; any other move counts as returning to its start (they take the rest out).
std::optional<Problem> pair_problem(const Move& leader, const Move& partner, double distance, const std::string& where);

} // namespace duet::danceplan
