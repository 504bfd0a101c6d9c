// check.cpp: checking a plan against rules and moves.
#include "check.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "duet/error.h"
#include "model.h"
#include "xml_util.h"

namespace duet::danceplan {

namespace {

bool starts_move(const PlanStep* prev, const PlanStep& s) {
    return !prev || move_beat(s) == 1 || s.move != prev->move || move_beat(s) <= move_beat(*prev);
}

std::string describe(const PlanStep& s) {
    return "Foot=" + std::to_string(s.foot) + " X=" + format_number(s.x) + " Z=" + format_number(s.z) +
           " Rot=" + format_number(s.rot) + " IK=" + ik_hand_name(s.ik.hand) +
           (s.ik.hand != IKHand::None ? "/" + s.ik.target : std::string());
}

bool same_step(const PlanStep& a, const PlanStep& b) {
    auto near = [](double x, double y) { return std::fabs(x - y) <= 1e-9; };
    return a.foot == b.foot && near(a.x, b.x) && near(a.z, b.z) && near(a.rot, b.rot) && a.ik.hand == b.ik.hand &&
           (a.ik.hand == IKHand::None || a.ik.target == b.ik.target);
}

class PlanChecker {
public:
    PlanChecker(const DancePlan& plan, const Model& model) : plan_(plan), m_(model), rules_(*model.rules) {
        // Transitions the combinations allow: (a, b) consecutive in one, and every first move.
        for (const auto& cat : m_.categories)
            for (const ModelCombo& c : cat) {
                if (!c.sequence.empty()) combo_first_.insert(c.sequence.front());
                for (size_t i = 1; i < c.sequence.size(); ++i) combo_pairs_.insert({c.sequence[i - 1], c.sequence[i]});
            }
    }

    std::vector<Problem> run() {
        const PlanStep* prev = nullptr;
        const PlanStep* prev_partner = nullptr;
        int prev_node = -1;
        const Move* prev_move = nullptr;
        int prev_beat = 0;
        for (const PlanBeat& b : plan_.beats) {
            if (prev_beat && dance_beat(b) != prev_beat + 1)
                error(b, "follows beat " + std::to_string(prev_beat) + " (expected every beat, " + std::to_string(prev_beat + 1) + " next)");
            prev_beat = dance_beat(b);
            if (!b.leader) {
                if (prev_move && prev && move_beat(*prev) < prev_move->beats) cut_off(b, *prev, *prev_move);
                error(b, "no leader step (expected one on every beat)");
                prev = nullptr, prev_move = nullptr, prev_node = -1;
                prev_partner = b.partner ? &*b.partner : nullptr;
                continue;
            }
            const PlanStep& l = *b.leader;
            int node = rules_.index(l.move);
            const Move* lm = m_.moves->leader(l.move);
            if (starts_move(prev, l)) {
                if (prev && prev_move && move_beat(*prev) < prev_move->beats) cut_off(b, *prev, *prev_move);
                if (move_beat(l) != 1)
                    error(b, "leader move " + l.move + " starts on MoveBeat=" + std::to_string(move_beat(l)) + " (expected 1)");
                if (node < 0)
                    error(b, "leader move " + l.move + ": no such move in " + rules_.path + did_you_mean(l.move, rules_.names()));
                else if (!rules_.graph[size_t(node)].active)
                    error(b, "leader move " + l.move + " is not Active in " + rules_.path);
                if (node >= 0 && prev_node >= 0 && !allowed(prev_node, node))
                    error(b, rules_.graph[size_t(prev_node)].type + " -> " + l.move +
                                 ": no <Edge> of " + rules_.graph[size_t(prev_node)].type + " and no combination leads there");
            } else if (move_beat(l) != move_beat(*prev) + 1) {
                error(b, "MoveBeat=" + std::to_string(move_beat(l)) + " of " + l.move + " follows MoveBeat=" +
                             std::to_string(move_beat(*prev)) + " (expected " + std::to_string(move_beat(*prev) + 1) + ")");
            }
            if (!lm) {
                if (node >= 0) error(b, "leader move " + l.move + ": no such leader move in " + m_.moves->path);
            } else {
                bool ik = node < 0 || rules_.graph[size_t(node)].ik;
                compare(b, "leader", l, b.leader_and, *lm, ik);
            }
            if (b.partner) partner(b, l, node, ik_on(node), starts_move(prev_partner, *b.partner));
            prev = &l, prev_move = lm, prev_node = node;
            prev_partner = b.partner ? &*b.partner : nullptr;
        }
        if (prev && prev_move && move_beat(*prev) < prev_move->beats && !plan_.beats.empty())
            problems_.push_back(error_problem(at_line(source(), plan_.beats.back().line,
                                                      "beat " + std::to_string(dance_beat(plan_.beats.back())) + ": the plan ends inside move " +
                                                          prev->move + " at MoveBeat=" + std::to_string(move_beat(*prev)) + " of " +
                                                          std::to_string(prev_move->beats))));
        int counted = count_moves(plan_);
        if (plan_.moves != counted)
            problems_.push_back(warning_problem(at_line(source(), 0, "Moves=\"" + std::to_string(plan_.moves) + "\" but the plan holds " +
                                                                         std::to_string(counted) + " leader moves")));
        std::stable_partition(problems_.begin(), problems_.end(), [](const Problem& p) { return p.error(); });
        return problems_;
    }

private:
    std::string source() const { return plan_.source.empty() ? std::string("danceplan") : plan_.source; }
    void error(const PlanBeat& b, const std::string& message) {
        problems_.push_back(error_problem(at_line(source(), b.line, "beat " + std::to_string(dance_beat(b)) + ": " + message)));
    }
    void cut_off(const PlanBeat& b, const PlanStep& prev, const Move& move) {
        error(b, "move " + prev.move + " is cut off after MoveBeat=" + std::to_string(move_beat(prev)) + " of " + std::to_string(move.beats));
    }
    bool ik_on(int node) const { return node < 0 || rules_.graph[size_t(node)].ik; }

    bool allowed(int a, int b) const {
        const auto& e = m_.graph[size_t(a)].edges;
        return std::find(e.begin(), e.end(), b) != e.end() || combo_first_.count(b) || combo_pairs_.count({a, b});
    }

    void compare(const PlanBeat& b, const char* who, const PlanStep& s, const std::optional<PlanStep>& and_step,
                 const Move& move, bool ik) {
        if (s.beat_in_move < 0 || s.beat_in_move >= move.beats) {
            error(b, std::string(who) + " MoveBeat=" + std::to_string(move_beat(s)) + " does not fit " + move.type + " of Beats=" +
                         std::to_string(move.beats));
            return;
        }
        PlanStep want = resolve_step_on(move, s.beat_in_move);
        if (!ik) want.ik = IKState{};
        if (!same_step(s, want))
            error(b, std::string(who) + " step " + describe(s) + " differs from " + move.type + " beat " +
                         std::to_string(move_beat(s)) + " in " + m_.moves->path + ": " + describe(want));
        // The step on the "and" after the beat: there exactly when the move has one.
        std::optional<PlanStep> want_and = resolve_and_step_after(move, s.beat_in_move);
        if (want_and && !ik) want_and->ik = IKState{};
        const std::string half = std::to_string(move_beat(s)) + ".5";
        if (want_and && !and_step)
            error(b, std::string(who) + " has no step on beat " + half + " of " + move.type + " (expected " + describe(*want_and) + ")");
        else if (!want_and && and_step)
            error(b, std::string(who) + " step " + describe(*and_step) + " on beat " + half + ", where " + move.type + " has none");
        else if (want_and && !same_step(*and_step, *want_and))
            error(b, std::string(who) + " step " + describe(*and_step) + " differs from " + move.type + " beat " + half + " in " +
                         m_.moves->path + ": " + describe(*want_and));
    }

    // The partner step; the partner move itself is judged once, where it starts.
    void partner(const PlanBeat& b, const PlanStep& l, int node, bool ik, bool starts) {
        const PlanStep& p = *b.partner;
        const Move* pm = m_.moves->partner(p.move);
        if (!pm) {
            if (starts)
                error(b, "partner move " + p.move + ": no such partner move in " + m_.moves->path +
                             did_you_mean(p.move, m_.moves->partner_names()));
            return;
        }
        if (node >= 0 && starts) {
            const auto& matches = rules_.graph[size_t(node)].matches;
            bool matched = std::any_of(matches.begin(), matches.end(), [&](const NameRef& r) { return r.name == p.move; });
            if (!matched) error(b, "partner move " + p.move + " is no <Match> of leader move " + l.move);
        }
        if (move_beat(p) != move_beat(l))
            error(b, "partner MoveBeat=" + std::to_string(move_beat(p)) + " differs from the leader's " + std::to_string(move_beat(l)));
        compare(b, "partner", p, b.partner_and, *pm, ik);
    }

    const DancePlan& plan_;
    const Model& m_;
    const Rules& rules_;
    std::set<int> combo_first_;
    std::set<std::pair<int, int>> combo_pairs_;
    std::vector<Problem> problems_;
};

} // namespace

int count_moves(const DancePlan& plan) {
    int n = 0;
    const PlanStep* prev = nullptr;
    for (const PlanBeat& b : plan.beats) {
        if (b.leader && starts_move(prev, *b.leader)) ++n;
        prev = b.leader ? &*b.leader : nullptr;
    }
    return n;
}

std::vector<Problem> check_plan(const DancePlan& plan, const Rules& rules, const MoveSet& moves) {
    Model model = build_model(rules, moves);
    return PlanChecker(plan, model).run();
}

} // namespace duet::danceplan
