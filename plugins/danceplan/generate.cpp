// generate.cpp: the danceplan generator (see generate.h for the procedure).
#include "generate.h"

#include <algorithm>
#include <cmath>

#include "duet/error.h"
#include "duet/random.h"
#include "model.h"
#include "move_end.h"
#include "xml_util.h"

namespace duet::danceplan {

double beats_per_second(const Song& song) {
    double bps = song.bpm() / 60.0;
    const auto& b = song.beats;
    if (b.size() >= 2 && b.back().time > b.front().time) bps = double(b.size() - 1) / (b.back().time - b.front().time);
    return std::round(bps * 1e6) / 1e6;
}

namespace {

double micro(double t) { return std::round(t * 1e6) / 1e6 + 0.0; }

// Endings that bring the couple back within this much of the nearest are as good as it.
constexpr double kHomeCm = 1.0;

class Generator {
public:
    Generator(const Model& model, const Song& song, const GenerateOptions& options, DancePlan& plan)
        : m_(model), song_(song), options_(options), plan_(plan), rng_(options.seed),
          beats_(int(song.beats.size())),
          parts_(song_parts(song, beats_, *model.rules, part_ends(*model.rules, options.parts))) {}

    // Continues the plan from song beat `pos` (0-based), after graph move `prev` (-1: none yet).
    void run(int pos, int prev) {
        pos_ = pos;
        prev_ = prev;
        for (const PlanBeat& b : plan_.beats)  // the kept beats of regenerate_from
            if (b.leader && b.leader->beat_in_move == 0)
                if (const Move* lm = m_.moves->leader(b.leader->move)) at_ = then(at_, danced_end(*lm));
        choose_ending();
        if (prev_ < 0) {
            if (fits(leader(m_.first).beats)) place(m_.first);
            else warn("the first move " + m_.rules->graph[size_t(m_.first)].type + " does not fit before the end of the song");
        }
        while (prev_ >= 0 && pos_ < beats_ && choose()) {}
        if (ending_) {
            choose_homeward_ending();
            for (int node : ending_->sequence) place(node);
        }
        plan_.still_beats = beats_ - pos_;
    }

private:
    const Move& leader(int node) const { return *m_.graph[size_t(node)].leader; }
    bool fits(int beats) const { return pos_ + beats + reserve_ <= beats_; }
    void warn(const std::string& w) { plan_.warnings.push_back("generate: " + w); }

    void choose_ending() {
        if (m_.ending < 0) return;
        std::vector<const ModelCombo*> usable;
        for (const ModelCombo& c : m_.categories[size_t(m_.ending)])
            if (pos_ + c.beats <= beats_) usable.push_back(&c);
        if (usable.empty()) {
            warn("no combination of category " + m_.rules->categories[size_t(m_.ending)].type +
                 " fits in the song's " + std::to_string(beats_ - pos_) + " beats; the plan ends without one");
            return;
        }
        ending_ = usable[rng_.below(uint32_t(usable.size()))];
        reserve_ = ending_->beats;
    }

    // How far `e` leaves the couple from where it started: cm, and a degree counting as a cm.
    static double away(const MoveEnd& e) { return std::hypot(e.x, e.z) + std::abs(std::remainder(e.yaw, 360.0)); }

    // Of the ending combinations that fit, those that bring the leader (and with him, the moves
    // matching face to face, the partner) back nearest to where he started: an odd number of
    // place changes needs one more. The drawn ending stays when it is among them.
    void choose_homeward_ending() {
        std::vector<const ModelCombo*> best;
        double nearest = 0;
        for (const ModelCombo& c : m_.categories[size_t(m_.ending)]) {
            if (pos_ + c.beats > beats_) continue;
            MoveEnd e = at_;
            for (int node : c.sequence) e = then(e, danced_end(leader(node)));
            const double d = away(e);
            if (best.empty() || d < nearest - kHomeCm) best.clear(), nearest = d;
            if (d <= nearest + kHomeCm) best.push_back(&c);
        }
        if (best.empty() || std::find(best.begin(), best.end(), ending_) != best.end()) return;
        ending_ = best[rng_.below(uint32_t(best.size()))];
    }

    // One choice: a combination or an independent move. False when nothing fits any more.
    bool choose() {
        int cat = parts_[size_t(pos_)];
        combos_.clear();
        if (cat >= 0)
            for (const ModelCombo& c : m_.categories[size_t(cat)])
                if (fits(c.beats)) combos_.push_back(&c);
        bool combination = rng_.uniform() < options_.combination_chance && !combos_.empty();
        if (!combination) {
            edges_.clear();
            for (int e : m_.graph[size_t(prev_)].edges)
                if (fits(leader(e).beats)) edges_.push_back(e);
            if (!edges_.empty()) {
                place(edges_[rng_.below(uint32_t(edges_.size()))]);
                return true;
            }
            if (combos_.empty()) return false;
        }
        const ModelCombo* c = combos_[rng_.below(uint32_t(combos_.size()))];
        for (int node : c->sequence) place(node);
        return true;
    }

    // Appends one leader move with a random matching partner move.
    void place(int node) {
        const ModelMove& mm = m_.graph[size_t(node)];
        const Move& lm = *mm.leader;
        const Move* pm = mm.matches.empty() ? nullptr : mm.matches[rng_.below(uint32_t(mm.matches.size()))];
        for (int b = 0; b < lm.beats; ++b) {
            PlanBeat pb;
            pb.song_beat = pos_ + b;
            pb.time = micro(song_.beats[size_t(pos_ + b)].time);
            pb.leader = resolve_step_on(lm, b);
            if (pm && b < pm->beats) pb.partner = resolve_step_on(*pm, b);
            pb.leader_and = resolve_and_step_after(lm, b);
            if (pm && b < pm->beats) pb.partner_and = resolve_and_step_after(*pm, b);
            if (!mm.rule->ik) {
                pb.leader->ik = IKState{};
                if (pb.partner) pb.partner->ik = IKState{};
                if (pb.leader_and) pb.leader_and->ik = IKState{};
                if (pb.partner_and) pb.partner_and->ik = IKState{};
            }
            plan_.beats.push_back(std::move(pb));
        }
        pos_ += lm.beats;
        at_ = then(at_, danced_end(lm));
        prev_ = node;
        ++plan_.moves;
    }

    const Model& m_;
    const Song& song_;
    const GenerateOptions& options_;
    DancePlan& plan_;
    Random rng_;
    int beats_;
    std::vector<int> parts_;
    int pos_ = 0, prev_ = -1, reserve_ = 0;
    const ModelCombo* ending_ = nullptr;
    MoveEnd at_;  // where the leader stands after the moves so far, in his starting frame
    std::vector<const ModelCombo*> combos_;
    std::vector<int> edges_;
};

Model checked_model(const Song& song, const Rules& rules, const MoveSet& moves, const GenerateOptions& options) {
    if (song.beats.empty()) throw Error("generate: the song " + song.path + " has no beats (expected a song with a beat grid)");
    if (song.beats.size() > size_t(kMaxSongBeats))
        throw Error("generate: the song has " + std::to_string(song.beats.size()) + " beats (at most " +
                    std::to_string(kMaxSongBeats) + " accepted)");
    if (!(options.combination_chance >= 0 && options.combination_chance <= 1))
        throw Error("generate: combination_chance = " + format_number(options.combination_chance) + " (expected 0..1)");
    Model model = build_model(rules, moves, options.first);
    std::string errors;
    int count = 0;
    for (const Problem& p : model.problems)
        if (p.error()) errors += "\n  " + p.message, ++count;
    if (count) throw Error("generate: the rules and moves have " + std::to_string(count) + " error" + (count > 1 ? "s" : "") + ":" + errors);
    return model;
}

DancePlan new_plan(const Song& song, const Model& model, const GenerateOptions& options) {
    DancePlan plan;
    plan.beats_per_second = beats_per_second(song);
    plan.seed = options.seed;
    if (!song.path.empty()) plan.song = song.path;
    for (const Problem& p : model.problems) plan.warnings.push_back(p.message);
    plan.beats.reserve(song.beats.size());
    return plan;
}

} // namespace

DancePlan generate(const Song& song, const Rules& rules, const MoveSet& moves, const GenerateOptions& options) {
    Model model = checked_model(song, rules, moves, options);
    DancePlan plan = new_plan(song, model, options);
    Generator(model, song, options, plan).run(0, -1);
    return plan;
}

DancePlan regenerate_from_song_beat(const DancePlan& old, int song_beat, const Song& song, const Rules& rules, const MoveSet& moves,
                          const GenerateOptions& options) {
    Model model = checked_model(song, rules, moves, options);
    DancePlan plan = new_plan(song, model, options);
    // The cut: the first kept-out beat, moved back to the start of its move.
    size_t cut = 0;
    while (cut < old.beats.size() && old.beats[cut].song_beat < song_beat) ++cut;
    while (cut > 0 && cut < old.beats.size() && old.beats[cut].leader && old.beats[cut].leader->beat_in_move > 0) --cut;
    int prev = -1, pos = 0;
    for (size_t i = 0; i < cut; ++i) {
        const PlanBeat& b = old.beats[i];
        plan.beats.push_back(b);
        if (b.leader && b.leader->beat_in_move == 0) ++plan.moves;
        pos = b.song_beat + 1;
    }
    if (cut > 0) {
        const PlanBeat& last = old.beats[cut - 1];
        if (!last.leader) throw Error("regenerate_from: beat " + std::to_string(dance_beat(last)) + " before the cut has no leader step to continue from");
        prev = rules.index(last.leader->move);
        if (prev < 0)
            throw Error("regenerate_from: the last kept move " + last.leader->move + " (beat " + std::to_string(dance_beat(last)) +
                        "): no such move in " + rules.path + did_you_mean(last.leader->move, rules.names()));
        if (pos > int(song.beats.size()))
            throw Error("regenerate_from: the kept beats reach beat " + std::to_string(pos) + " but the song has only " +
                        std::to_string(song.beats.size()));
    }
    Generator(model, song, options, plan).run(pos, prev);
    return plan;
}

} // namespace duet::danceplan
