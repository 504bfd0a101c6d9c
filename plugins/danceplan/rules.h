// rules.h: the rules file (<DanceRules>, thesis 3.2): the move graph (transitions and pairings)
// and the combinations per time group.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "music.h"
#include "problem.h"

namespace duet::danceplan {

// Most repetitions of one move in a combination (a guard against runaway combos).
constexpr int kMaxTimes = 1000;

// A move named by an <Edge>, <Match> or combination <Move>, with where it was named.
struct NameRef {
    std::string name;
    int line = 0;
};

// A leader move of the <MoveGraph>.
struct GraphMove {
    std::string type;
    bool active = true;       // Active="False" takes it out of generation
    bool ik = true;           // IK="Off" switches hand IK off during it
    std::vector<NameRef> edges;    // moves that may follow it
    std::vector<NameRef> matches;  // partner moves that may pair with it
    int line = 0;
};

struct ComboMove {
    std::string type;
    int times = 1;
    int line = 0;
};

struct Combo {
    std::string name;
    std::vector<ComboMove> moves;
    int line = 0;
};

// A time group: the combinations available in one part of the song.
struct Category {
    std::string type;
    std::vector<Combo> combos;
    int line = 0;
};

struct Rules {
    std::string path;
    std::vector<GraphMove> graph;              // in file order; graph[0] is the default first move
    std::map<std::string, int, std::less<>> by_type;
    std::vector<Category> categories;          // in file order
    std::vector<Problem> problems;             // warnings found while reading (counts)
    DanceMusic music;                          // the root's Tempo, Meter, Count (music.h)
    int line = 0;                              // the root element's line

    const GraphMove* find(std::string_view type) const;
    int index(std::string_view type) const;     // -1 when absent
    std::vector<std::string> names() const;
    // The category named `type` (case-insensitive), or -1.
    int category(std::string_view type) const;
    std::vector<std::string> category_names() const;
};

// Reads a rules file from its bytes; `path` names it in messages. Throws duet::Error on the
// first structural problem (missing or malformed attributes, unknown elements, duplicate move
// types or category types). Names that lead nowhere are not refused here: lint() reports them
// against a moves file. Count attributes that disagree become warnings in Rules::problems.
Rules load_rules(std::string_view bytes, const std::string& path);

} // namespace duet::danceplan
