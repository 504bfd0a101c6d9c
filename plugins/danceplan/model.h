// model.h: rules and moves joined into what the generator walks — and every problem found
// on the way (danceplan.lint).
//
// What counts as what:
//   errors   (generation refuses): a graph move missing from the moves file's leader moves, an
//            <Edge> naming no graph move, a <Match> naming no partner move, a <Match> whose
//            partner move has other Beats than the leader move (danced beat by beat, it would
//            leave her standing or be cut).
//   warnings (reported; generation goes on): count attributes that disagree; a combination
//            naming an unknown or inactive move (the combination is skipped); consecutive moves
//            of a combination that no <Edge> joins; moves unreachable from the first move;
//            moves with no way on; a move that does not end in a stance turned by whole half
//            turns, a step that turns its foot more than half a turn, and a leader and partner
//            move that do not end face to face (move_end.h).
#pragma once

#include <string>
#include <vector>

#include "moves.h"
#include "problem.h"
#include "rules.h"

namespace duet::danceplan {

struct ModelMove {
    const GraphMove* rule = nullptr;
    const Move* leader = nullptr;                // nullptr only when lint found an error
    std::vector<int> edges;                      // indices of Active moves that may follow
    std::vector<const Move*> matches;            // partner moves that may pair with it
};

// A combination the generator may use: every move known and Active.
struct ModelCombo {
    const Combo* combo = nullptr;
    std::vector<int> sequence;  // graph indices, each move repeated Times
    int beats = 0;              // total length
};

struct Model {
    const Rules* rules = nullptr;
    const MoveSet* moves = nullptr;
    std::vector<ModelMove> graph;                      // parallel to rules->graph
    std::vector<std::vector<ModelCombo>> categories;   // parallel to rules->categories
    int first = 0;                                     // graph index of the first move
    int ending = -1;                                   // category index of "Ending", or -1
    std::vector<Problem> problems;                     // reading warnings + everything above
};

// Joins `rules` and `moves`; `first` names the first move ("" = the graph's first move). A
// `first` that is unknown or inactive is an error problem. Both arguments must outlive the model.
Model build_model(const Rules& rules, const MoveSet& moves, const std::string& first = "");

// Every problem, errors first in file order, then warnings (danceplan.lint).
std::vector<Problem> lint(const Rules& rules, const MoveSet& moves, const std::string& first = "");

} // namespace duet::danceplan
