// DancePlan + Song -> Footplan (footplan_convert.h).
#include "duet/footplan_convert.h"

#include "duet/beat_clock.h"
#include "duet/error.h"
#include "duet/motion.h"

#include <algorithm>
#include <cmath>

namespace duet {

namespace {

constexpr double kDeg = M_PI / 180.0;

// Rotates a floor point (x, z) by `a` radians about +Y (counter-clockwise seen from above).
void rotate_xz(double& x, double& z, double a) {
    const double c = std::cos(a), s = std::sin(a);
    const double nx = x * c + z * s, nz = -x * s + z * c;
    x = nx, z = nz;
}

// One planned step of one dancer.
struct DancerStep {
    int beat = 0;        // 0-based song beat
    double time = 0;     // touch-down
    const PlanStep* step = nullptr;
    bool half = false;   // on the "and" after `beat` (PlanBeat::leader_and / partner_and)
};

// A move as danced: consecutive steps of one ParentMove with increasing MoveBeat.
std::vector<std::vector<DancerStep>> split_into_moves(const std::vector<DancerStep>& steps) {
    std::vector<std::vector<DancerStep>> moves;
    for (const DancerStep& s : steps) {
        const DancerStep& last = moves.empty() ? s : moves.back().back();
        const bool same = !moves.empty() && last.step->move == s.step->move &&
                          (last.step->beat_in_move < s.step->beat_in_move ||
                           (last.step->beat_in_move == s.step->beat_in_move && !last.half && s.half));
        if (!same) moves.emplace_back();
        moves.back().push_back(s);
    }
    return moves;
}

// Where each foot lands, move by move, with the drift taken out if asked.
struct Placed {
    DancerStep at;
    Foot foot;
    FootPlacement f0, f1, sup;
};

std::vector<Placed> place_steps(const std::string& dancer, const std::vector<DancerStep>& steps, FootPlacement feet[2],
                                const FootplanOptions& o, std::vector<MoveDrift>& drifts) {
    std::vector<Placed> out;
    for (const std::vector<DancerStep>& move : split_into_moves(steps)) {
        // Raw pass: the footprints as written, from the state at the move's start.
        const FootPlacement start[2] = {feet[0], feet[1]};
        FootPlacement cur[2] = {feet[0], feet[1]};
        std::vector<FootPlacement> raw;
        std::vector<int> ordinal;  // k: this is the k-th placement of its foot in the move
        int count[2] = {0, 0};
        for (const DancerStep& s : move) {
            const int f = s.step->foot;
            if (f != kFootLeft && f != kFootRight) { raw.push_back({}), ordinal.push_back(0); continue; }
            cur[f] = from_relative(cur[1 - f], {s.step->x, s.step->z, wrap_angle(s.step->rot * kDeg)});
            raw.push_back(cur[f]);
            ordinal.push_back(++count[f]);
        }
        // Drift: each foot's end against its start.
        double turn[2], dist = 0, deg = 0;
        for (int f = 0; f < 2; ++f) {
            turn[f] = wrap_angle(cur[f].yaw - start[f].yaw);
            dist = std::max(dist, std::hypot(cur[f].x - start[f].x, cur[f].z - start[f].z));
            deg = std::max(deg, std::abs(turn[f]) / kDeg);
        }
        const bool travels = deg >= 180 - o.travel_degrees;  // a place change on purpose: kept as written
        const bool drifts_off = !travels && (dist > o.drift_cm || deg > o.drift_degrees);
        if (drifts_off)
            drifts.push_back({dancer, move.front().step->move, move.front().beat, move.back().beat, dist, deg, o.correct_drift});
        // The correction of the k-th of n placements of a foot: k/n of the rigid motion that
        // takes the foot's end placement back onto its start.
        auto corrected = [&](int f, FootPlacement p, int k) {
            if (!o.correct_drift || travels || count[f] == 0) return p;
            const double a = double(k) / count[f];
            double x = p.x - cur[f].x, z = p.z - cur[f].z;
            rotate_xz(x, z, -a * turn[f]);
            p.x = x + cur[f].x + a * (start[f].x - cur[f].x);
            p.z = z + cur[f].z + a * (start[f].z - cur[f].z);
            p.yaw = wrap_angle(p.yaw - a * turn[f]);
            return p;
        };
        for (size_t i = 0; i < move.size(); ++i) {
            const int f = move[i].step->foot;
            if (f != kFootLeft && f != kFootRight) continue;
            Placed p;
            p.at = move[i];
            p.foot = Foot(f);
            p.f0 = feet[f];
            p.sup = feet[1 - f];
            p.f1 = corrected(f, raw[i], ordinal[i]);
            feet[f] = p.f1;
            out.push_back(p);
        }
    }
    return out;
}

DancerFootplan convert_dancer(const std::string& dancer, const DancePlan& plan, const BeatClock& clock, double duration,
                              FootPlacement left, FootPlacement right, const FootplanOptions& o,
                              std::vector<MoveDrift>& drifts) {
    DancerFootplan fp;
    fp.dancer = dancer;
    fp.left = left, fp.right = right;
    fp.duration = duration;
    std::vector<DancerStep> steps;
    for (const PlanBeat& b : plan.beats) {
        const bool leader = dancer == "leader";
        const std::optional<PlanStep>& s = leader ? b.leader : b.partner;
        if (s) steps.push_back({b.song_beat, clock.time(b), &*s});
        // The "and" after the beat: half a beat on the song's clock.
        const std::optional<PlanStep>& a = leader ? b.leader_and : b.partner_and;
        if (a) steps.push_back({b.song_beat, clock.time(double(b.song_beat) + 0.5), &*a, true});
    }
    FootPlacement feet[2] = {left, right};
    const std::vector<Placed> placed = place_steps(dancer, steps, feet, o, drifts);
    double previous_touch = 0;
    for (size_t i = 0; i < placed.size(); ++i) {
        const Placed& p = placed[i];
        Footstep s;
        s.foot = p.foot;
        s.f0 = p.f0, s.f1 = p.f1, s.sup = p.sup;
        s.touch_down = p.at.time;
        // The previous beat, or for a step on the "and" or just after one, the previous half
        // beat: quick steps swing in half the time (about 0.12 s at 120 bpm with stance_ratio 0.5).
        const bool quick = p.at.half || (i > 0 && placed[i - 1].at.half && placed[i - 1].at.beat == p.at.beat - 1);
        const double at_beat = double(p.at.beat) + (p.at.half ? 0.5 : 0.0);
        const double before = clock.time(at_beat - (quick ? 0.5 : 1.0));
        s.start = i == 0 ? std::min(0.0, s.touch_down) : previous_touch;
        s.lift_off = std::clamp(before + o.stance_ratio * (s.touch_down - before), s.start, s.touch_down);
        s.beat = p.at.beat;
        s.move = p.at.step->move;
        previous_touch = s.touch_down;
        fp.steps.push_back(s);
    }
    for (size_t i = 0; i < fp.steps.size(); ++i)
        fp.steps[i].end = i + 1 < fp.steps.size() ? fp.steps[i + 1].lift_off : std::max(duration, fp.steps[i].touch_down);
    return fp;
}

} // namespace

void neutral_stance(double x, double z, double yaw, double width, FootPlacement& left, FootPlacement& right) {
    // The foot frame's +Z (right) is (sin yaw, cos yaw) in (x, z).
    const double rx = std::sin(yaw) * width / 2, rz = std::cos(yaw) * width / 2;
    left = {x - rx, z - rz, wrap_angle(yaw)};
    right = {x + rx, z + rz, wrap_angle(yaw)};
}

FootplanResult make_footplans(const DancePlan& plan, const Song& song, const FootplanOptions& o) {
    if (!(o.stance_ratio > 0 && o.stance_ratio < 1))
        throw Error("footplans: stance_ratio " + std::to_string(o.stance_ratio) + " (expected a number between 0 and 1, exclusive)");
    if (!(o.distance >= 0 && o.distance < 1e6))  // 10 km: no dance floor is wider
        throw Error("footplans: distance " + std::to_string(o.distance) + " (expected a distance in cm, 0 or more)");
    if (!(o.stance_width > 0 && o.stance_width < 1e4))
        throw Error("footplans: stance_width " + std::to_string(o.stance_width) + " (expected a positive width in cm)");
    int last_beat = -1;  // messages quote the plan file's 1-based DanceBeat
    for (const PlanBeat& b : plan.beats) {
        if (b.song_beat < 0) throw Error(at_line(plan.source.empty() ? "danceplan" : plan.source, b.line,
                                                 "DanceBeat " + std::to_string(dance_beat(b)) + " (expected a song beat, 1 or more)"));
        if (b.song_beat <= last_beat)
            throw Error(at_line(plan.source.empty() ? "danceplan" : plan.source, b.line,
                                "DanceBeat " + std::to_string(dance_beat(b)) + " after beat " + std::to_string(last_beat + 1) +
                                    " (expected increasing beats)"));
        last_beat = b.song_beat;
    }
    const BeatClock clock(&song, &plan);
    const double duration = std::max({song.duration, clock.time(double(plan.song_beats())), 0.0});
    FootplanResult r;
    FootPlacement l, rt;
    neutral_stance(0, 0, 0, o.stance_width, l, rt);
    r.footplan.leader = convert_dancer("leader", plan, clock, duration, l, rt, o, r.drifts);
    neutral_stance(o.distance, 0, M_PI, o.stance_width, l, rt);
    r.footplan.partner = convert_dancer("partner", plan, clock, duration, l, rt, o, r.drifts);
    return r;
}

} // namespace duet
