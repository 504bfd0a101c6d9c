// model.cpp: joining rules and moves, and the lint checks that come with it.
#include "model.h"

#include <algorithm>
#include <set>

#include "duet/error.h"
#include "duet/footplan_convert.h"
#include "move_end.h"
#include "xml_util.h"

namespace duet::danceplan {

namespace {

std::string at(const std::string& path, int line, const std::string& element, const std::string& message) {
    return at_line(path, line, element + ": " + message);
}

// "moves.xml:12": where a move is written, inside a message about another file.
std::string place(const std::string& path, int line) { return path + ":" + std::to_string(line); }

std::string tag(const char* name, const std::string& type) { return "<" + std::string(name) + " Type=\"" + type + "\">"; }

// The moves whose edges are not yet followed; a plain BFS over the Active graph.
std::vector<bool> reachable(const Model& m, const std::vector<int>& starts) {
    std::vector<bool> seen(m.graph.size(), false);
    std::vector<int> todo;
    for (int s : starts)
        if (s >= 0 && !seen[size_t(s)]) seen[size_t(s)] = true, todo.push_back(s);
    while (!todo.empty()) {
        int i = todo.back();
        todo.pop_back();
        for (int j : m.graph[size_t(i)].edges)
            if (!seen[size_t(j)]) seen[size_t(j)] = true, todo.push_back(j);
    }
    return seen;
}

bool joined(const Model& m, int a, int b) {
    const auto& e = m.graph[size_t(a)].edges;
    return std::find(e.begin(), e.end(), b) != e.end();
}

} // namespace

Model build_model(const Rules& rules, const MoveSet& moves, const std::string& first) {
    Model m;
    m.rules = &rules;
    m.moves = &moves;
    m.problems = rules.problems;
    m.problems.insert(m.problems.end(), moves.problems.begin(), moves.problems.end());
    std::vector<Problem> warnings;
    const std::string& rp = rules.path;
    const std::vector<std::string> graph_names = rules.names();

    // Each move the rules use, checked once: does it end ready for the next one, and does every
    // step turn its foot at most half a turn?
    std::set<const Move*> turn_checked;
    auto check_turn = [&](const Move* mv) {
        if (mv && turn_checked.insert(mv).second) {
            if (auto p = turn_problem(*mv, moves.path)) warnings.push_back(*p);
            if (auto p = step_turn_problem(*mv, moves.path)) warnings.push_back(*p);
        }
    };
    m.graph.resize(rules.graph.size());
    for (size_t i = 0; i < rules.graph.size(); ++i) {
        const GraphMove& g = rules.graph[i];
        ModelMove& mm = m.graph[i];
        mm.rule = &g;
        mm.leader = moves.leader(g.type);
        check_turn(mm.leader);
        if (!mm.leader)
            m.problems.push_back(error_problem(at(rp, g.line, tag("Move", g.type),
                                                  g.type + ": no such leader move in " + moves.path +
                                                      did_you_mean(g.type, moves.leader_names()))));
        for (const NameRef& e : g.edges) {
            int j = rules.index(e.name);
            if (j < 0)
                m.problems.push_back(error_problem(at(rp, e.line, tag("Edge", e.name) + " of " + g.type,
                                                      e.name + ": no such move" + did_you_mean(e.name, graph_names))));
            else if (rules.graph[size_t(j)].active && std::find(mm.edges.begin(), mm.edges.end(), j) == mm.edges.end())
                mm.edges.push_back(j);
        }
        for (const NameRef& p : g.matches) {
            const Move* pm = moves.partner(p.name);
            if (!pm) {
                m.problems.push_back(error_problem(at(rp, p.line, tag("Match", p.name) + " of " + g.type,
                                                      p.name + ": no such partner move in " + moves.path +
                                                          did_you_mean(p.name, moves.partner_names()))));
                continue;
            }
            check_turn(pm);
            // The partner dances her move beat by beat with his: a shorter one would leave her
            // standing, a longer one be cut, so the pair is refused, not danced.
            if (mm.leader && pm->beats != mm.leader->beats) {
                m.problems.push_back(error_problem(at(rp, p.line, tag("Match", p.name) + " of " + g.type,
                                                      p.name + " has " + std::to_string(pm->beats) + " beats (" +
                                                          place(moves.path, pm->line) + ") but " + g.type + " has " +
                                                          std::to_string(mm.leader->beats) + " (" + place(moves.path, mm.leader->line) +
                                                          "; expected the same Beats: the partner's steps pair with the leader's beat by beat)")));
                continue;
            }
            mm.matches.push_back(pm);
            if (mm.leader)
                if (auto pp = pair_problem(*mm.leader, *pm, kPartnerDistance, at_line(rp, p.line, tag("Match", p.name) + " of " + g.type)))
                    warnings.push_back(*pp);
        }
    }

    // The first move.
    if (first.empty()) {
        m.first = 0;
    } else if ((m.first = rules.index(first)) < 0) {
        m.first = 0;
        m.problems.push_back(error_problem(at_line(rp, 0, "first move " + first + ": no such move" + did_you_mean(first, graph_names))));
    }
    if (!rules.graph.empty() && !rules.graph[size_t(m.first)].active)
        m.problems.push_back(error_problem(at(rp, rules.graph[size_t(m.first)].line, tag("Move", rules.graph[size_t(m.first)].type),
                                              "the first move is not Active (expected Active=\"True\")")));

    // Combinations: usable only when every move is known and Active.
    m.categories.resize(rules.categories.size());
    for (size_t c = 0; c < rules.categories.size(); ++c) {
        const Category& cat = rules.categories[c];
        if (same_ignoring_case(cat.type, "Ending")) m.ending = int(c);
        for (const Combo& combo : cat.combos) {
            ModelCombo mc;
            mc.combo = &combo;
            bool usable = true;
            std::string where = " in combination " + cat.type + "/" + combo.name;
            for (const ComboMove& cm : combo.moves) {
                int j = rules.index(cm.type);
                if (j < 0) {
                    warnings.push_back(warning_problem(at(rp, cm.line, tag("Move", cm.type) + where,
                                                          cm.type + ": no such move" + did_you_mean(cm.type, graph_names) +
                                                              " (the combination is skipped)")));
                    usable = false;
                    continue;
                }
                if (!rules.graph[size_t(j)].active) {
                    warnings.push_back(warning_problem(at(rp, cm.line, tag("Move", cm.type) + where,
                                                          cm.type + " is not Active (the combination is skipped)")));
                    usable = false;
                    continue;
                }
                const Move* lm = m.graph[size_t(j)].leader;
                for (int t = 0; t < cm.times; ++t) mc.sequence.push_back(j);
                mc.beats += lm ? lm->beats * cm.times : 0;
            }
            if (!usable) continue;
            for (size_t k = 1; k < mc.sequence.size(); ++k) {
                int a = mc.sequence[k - 1], b = mc.sequence[k];
                if (!joined(m, a, b)) {
                    warnings.push_back(warning_problem(at_line(rp, combo.line, "<Combo Name=\"" + combo.name + "\"> of category " + cat.type +
                                                                   ": no <Edge> joins " + rules.graph[size_t(a)].type + " to " +
                                                                   rules.graph[size_t(b)].type)));
                    break;
                }
            }
            m.categories[c].push_back(std::move(mc));
        }
    }

    // Reachability: from the first move and from every usable combination, along Active edges.
    std::vector<int> starts{m.first};
    for (const auto& cat : m.categories)
        for (const auto& mc : cat) starts.insert(starts.end(), mc.sequence.begin(), mc.sequence.end());
    std::vector<bool> seen = reachable(m, starts);
    for (size_t i = 0; i < rules.graph.size(); ++i) {
        const GraphMove& g = rules.graph[i];
        if (!g.active) continue;
        if (!seen[i])
            warnings.push_back(warning_problem(at(rp, g.line, tag("Move", g.type),
                                                  g.type + " is unreachable from the first move " + rules.graph[size_t(m.first)].type)));
        if (m.graph[i].edges.empty())
            warnings.push_back(warning_problem(at(rp, g.line, tag("Move", g.type),
                                                  g.type + " has no way on: no <Edge> leads to an Active move (only a combination can follow it)")));
    }
    m.problems.insert(m.problems.end(), warnings.begin(), warnings.end());
    std::stable_partition(m.problems.begin(), m.problems.end(), [](const Problem& p) { return p.error(); });
    return m;
}

std::vector<Problem> lint(const Rules& rules, const MoveSet& moves, const std::string& first) {
    return build_model(rules, moves, first).problems;
}

} // namespace duet::danceplan
