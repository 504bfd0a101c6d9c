// check.h: every place a plan leaves the rules and the moves (plan:check).
//
// Errors: a leader move that is no Active move of the rules or no leader move of the moves
// file; a move cut off or its beats out of order; a new move that neither an <Edge> of the move
// before, nor a combination (its next move, or its first), allows; a step whose foot,
// coordinates or IK differ from the moves file; a partner move that is no <Match> of its leader
// move, or whose beat differs from the leader's; gaps between beats.
// Warnings: a Moves attribute that disagrees with the moves counted.
#pragma once

#include <vector>

#include "duet/danceplan.h"
#include "moves.h"
#include "problem.h"
#include "rules.h"

namespace duet::danceplan {

std::vector<Problem> check_plan(const DancePlan& plan, const Rules& rules, const MoveSet& moves);

// Number of leader moves in the plan: a move starts where MoveBeat is 1, the move changes, or
// MoveBeat does not grow.
int count_moves(const DancePlan& plan);

} // namespace duet::danceplan
