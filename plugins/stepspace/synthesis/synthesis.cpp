// StepSpace synthesis (synthesis.h).
#include "synthesis.h"

#include "example_clip.h"
#include "step_warp.h"

#include "duet/error.h"
#include "duet/random.h"
#include "duet/text.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

namespace duet::stepspace {

namespace {

// Which clips a dancer may use.
std::vector<char> allowed_clips(const StepDatabase& db, const std::string& role, std::string& used) {
    std::vector<char> lead(db.clips().size()), follow(db.clips().size());
    bool any_lead = false, any_follow = false;
    for (size_t c = 0; c < db.clips().size(); ++c) {
        const std::string p = lower_case(db.clips()[c].path);
        lead[c] = p.find("leader") != std::string::npos;
        follow[c] = p.find("follower") != std::string::npos || p.find("partner") != std::string::npos;
        any_lead |= bool(lead[c]), any_follow |= bool(follow[c]);
    }
    if (any_lead && any_follow && (role == "leader" || role == "partner")) {
        used = role;
        return role == "leader" ? lead : follow;
    }
    used = "any";
    return std::vector<char>(db.clips().size(), 1);
}

// The query of a planned step: its placements relative to the support, its timings.
StepParams params_of(const Footstep& s) {
    StepParams p;
    const FootPlacement a = relative_to(s.sup, s.f0), b = relative_to(s.sup, s.f1);
    p.f0x = a.x, p.f0z = a.z, p.f0yaw = a.yaw;
    p.f1x = b.x, p.f1z = b.z, p.f1yaw = b.yaw;
    p.stance_before = s.stance_before(), p.swing = s.swing(), p.stance_after = s.stance_after();
    return p;
}

class Synthesizer {
public:
    Synthesizer(const DancerFootplan& plan, const StepDatabase& db, const SynthesisOptions& o) : plan_(plan), db_(db), o_(o) {
        weights_ = StepDatabase::unit_weights();
        weights_[6] = weights_[7] = weights_[8] = o.timing_weight;
        weights_[9] = 0;  // the plan does not say how the pelvis turns
    }

    Motion run(SynthesisReport& report) {
        allowed_ = allowed_clips(db_, o_.role.empty() ? plan_.dancer : o_.role, report.role);
        steps_ = plan_.steps;
        if (steps_.empty()) {  // nobody moves: hold a stance for the whole plan
            Footstep hold;
            hold.foot = Foot::Left;
            hold.f0 = hold.f1 = plan_.left;
            hold.sup = plan_.right;
            hold.end = plan_.duration;
            steps_.push_back(hold);
        }
        choose(report);
        Motion out;
        out.skeleton = db_.motion(db_.steps()[size_t(report.chosen.front().step)].clip)->skeleton;
        out.frame_time = 1.0 / o_.fps;
        out.source = "synthesized: " + plan_.dancer;
        out.resize(int(std::floor(std::max(plan_.duration, 0.0) * o_.fps + 1e-9)) + 1);
        skeleton_ = &out.skeleton;
        render(out, report);
        PlantOptions po;
        po.min_clearance = o_.min_clearance;
        report.plant = plant_feet(out, plan_, po);
        return out;
    }

private:
    ExampleClip& clip(int c) {
        auto it = clips_.find(c);
        if (it == clips_.end()) it = clips_.emplace(c, std::make_unique<ExampleClip>(db_.motion(c), *skeleton_)).first;
        return *it->second;
    }

    double clip_dt(const Step& s) const { return db_.clips()[size_t(s.clip)].frame_time; }

    // The k nearest allowed steps of a foot (ties to the lower index).
    std::vector<StepMatch> nearest(const StepParams& target, Foot foot) const {
        return db_.query(target, foot, std::max(1, o_.candidates), weights_, &allowed_);
    }

    // Sum over joints (the root excepted) of the squared angle between two poses.
    static double pose_mismatch(const LocalPose& a, const LocalPose& b) {
        double sum = 0;
        for (size_t j = 1; j < a.rotations.size() && j < b.rotations.size(); ++j) {
            const double d = std::min(1.0, std::abs(glm::dot(a.rotations[j], b.rotations[j])));
            const double angle = 2 * std::acos(d);
            sum += angle * angle;
        }
        return sum;
    }

    void choose(SynthesisReport& report) {
        Random rng(o_.seed);
        LocalPose prev_pose, pose;
        std::vector<int> uses(db_.steps().size(), 0);
        for (size_t i = 0; i < steps_.size(); ++i) {
            const Footstep& fs = steps_[i];
            std::vector<StepMatch> near = nearest(params_of(fs), fs.foot);
            if (near.empty())
                throw Error(std::string("synthesize: no example step of the ") + foot_name(fs.foot) + " foot for " + plan_.dancer +
                            " in the database (expected clips with steps of both feet)");
            if (i == 0) {
                skeleton_ = &db_.motion(db_.steps()[size_t(near.front().step)].clip)->skeleton;
                report.chosen.push_back({near.front().step, near.front().distance, 0});
                ++uses[size_t(near.front().step)];
            } else {
                std::vector<double> cost(near.size()), mismatch(near.size());
                double best = 1e300;
                for (size_t c = 0; c < near.size(); ++c) {
                    const Step& s = db_.steps()[size_t(near[c].step)];
                    clip(s.clip).sample(0.5 * (s.start + s.lift_off) * clip_dt(s), s.mirrored, pose);
                    mismatch[c] = pose_mismatch(prev_pose, pose);
                    // Each earlier use of the same example costs `repetition`: a step played again is
                    // a copied snippet (issue 15 counts them), so an unused near neighbour wins.
                    cost[c] = near[c].distance + o_.continuity * mismatch[c] + o_.repetition * uses[size_t(near[c].step)];
                    best = std::min(best, cost[c]);
                }
                std::vector<size_t> pool;
                for (size_t c = 0; c < near.size(); ++c)
                    if (cost[c] <= best * (1 + o_.variety) + 1e-12) pool.push_back(c);
                const size_t pick = pool.size() > 1 ? pool[rng.below(uint32_t(pool.size()))] : pool.front();
                report.chosen.push_back({near[pick].step, near[pick].distance, mismatch[pick]});
                ++uses[size_t(near[pick].step)];
            }
            const Step& s = db_.steps()[size_t(report.chosen.back().step)];
            clip(s.clip).sample(0.5 * (s.touch_down + s.end) * clip_dt(s), s.mirrored, prev_pose);
        }
    }

    // One planned step, fitted: its example, alignment and both time lines.
    struct Fitted {
        const Step* example;
        Rigid2D align;
        double plan_times[4], example_times[4];
        TimeWarp warp;
        double switch_time = 0;  // plan time from which this step is played (inertialized blending)
    };

    Fitted fit(size_t i, const ChosenStep& chosen) {
        const Footstep& fs = steps_[i];
        const Step& s = db_.steps()[size_t(chosen.step)];
        const ExampleClip& c = clip(s.clip);
        Fitted f;
        f.example = &s;
        f.align = align_step(c.placement(s.sup, s.mirrored), c.placement(s.f0, s.mirrored), c.placement(s.f1, s.mirrored), fs.sup,
                             fs.f0, fs.f1, o_.fit_weight);
        const double dt = clip_dt(s);
        const double p[4] = {fs.start, fs.lift_off, fs.touch_down, fs.end};
        // The example's touch-down: where its foot came to rest, which detection can place late
        // or early (a foot still coming down, which the plan's touch-down would then slam down).
        const int touch = std::clamp(c.rest_onset(s.touch_down, s.mirrored ? other_foot(s.foot) : s.foot), s.lift_off, std::max(s.lift_off, s.end));
        const double e[4] = {s.start * dt, s.lift_off * dt, touch * dt, s.end * dt};
        std::copy(p, p + 4, f.plan_times);
        std::copy(e, e + 4, f.example_times);
        f.warp = TimeWarp(p, e, o_.max_stretch, o_.max_squeeze);
        return f;
    }

    // The aligned pose of a fitted step at plan time t (before its start: the example's own
    // frames before it, played at the warp's first rate, for the blend's velocity).
    void pose_at(const Fitted& f, double t, LocalPose& out, bool extrapolate = false) {
        const Step& s = *f.example;
        clip(s.clip).sample(extrapolate ? f.warp.extrapolated(t) : f.warp.at(t), s.mirrored, out);
        const glm::dvec3 offset = skeleton_->joints[0].offset;
        out.root = f.align.apply(out.root + offset) - offset;
        out.rotations[0] = f.align.rotation() * out.rotations[0];
    }

    // The inertialized switch from what was played to a new step (Bollo, "Inertialization",
    // GDC 2018): at the switch the offset between the output and the new step, and its velocity,
    // are taken; the offset then decays to nothing over `blend_time` with a quintic of zero
    // acceleration at both ends and zero velocity at the end. The output keeps its position and
    // velocity through the switch, and the acceleration stays what the examples have plus
    // offset / blend_time² terms: no crossfade over a short double support, whose smoothstep
    // squeezes the two examples' difference into a tenth of a second (the lurches at example
    // transitions). Root position in world cm (offset and velocity), joint rotations as rotation
    // vectors of output * inverse(new), left-multiplied back (offset only: the joints' velocity
    // offsets, carried on by the quintic, overshot and leaned the built-in trunk by 22 degrees
    // where the examples lean 10; without them the lean stays within 13).
    struct Offset {
        double t0 = 0;
        bool on = false;
        glm::dvec3 x0{0.0}, v0{0.0};
        std::vector<glm::dvec3> rx0;
    };

    static glm::dvec3 rotation_vector(glm::dquat q) {
        if (q.w < 0) q = -q;
        const glm::dvec3 v(q.x, q.y, q.z);
        const double s = glm::length(v);
        if (s < 1e-12) return 2.0 * v;
        return v * (2 * std::atan2(s, q.w) / s);
    }
    static glm::dquat from_rotation_vector(const glm::dvec3& r) {
        const double a = glm::length(r);
        if (a < 1e-12) return glm::normalize(glm::dquat(1, 0.5 * r.x, 0.5 * r.y, 0.5 * r.z));
        const glm::dvec3 v = r * (std::sin(0.5 * a) / a);
        return glm::dquat(std::cos(0.5 * a), v.x, v.y, v.z);
    }

    // Starts the offset at frame f - 1 (the last one played) against step `fi` sampled there.
    void start_offset(const Motion& out, int f, const Fitted& fi, Offset& off) {
        const size_t nj = size_t(out.joints());
        const double dt = out.frame_time;
        off.on = true;
        off.t0 = (f - 1) * dt;
        off.rx0.assign(nj, glm::dvec3(0.0));
        pose_at(fi, off.t0, n1_, true);
        off.x0 = out.root_positions[size_t(f - 1)] - n1_.root;
        for (size_t j = 0; j < nj; ++j) off.rx0[j] = rotation_vector(out.rotations[size_t(f - 1) * nj + j] * glm::inverse(n1_.rotations[j]));
        off.v0 = glm::dvec3(0.0);
        if (f < 2) return;
        pose_at(fi, off.t0 - dt, n2_, true);
        off.v0 = ((out.root_positions[size_t(f - 1)] - out.root_positions[size_t(f - 2)]) - (n1_.root - n2_.root)) / dt;
    }

    // Adds the decayed offset at time t to pose a.
    void apply_offset(const Offset& off, double t, LocalPose& a) const {
        const double T = o_.blend_time, tau = t - off.t0;
        if (!off.on || !(T > 0) || tau >= T) return;
        const double u = tau / T, u3 = u * u * u, u4 = u3 * u, u5 = u4 * u;
        const double kx = 1 - 10 * u3 + 15 * u4 - 6 * u5, kv = T * (u - 6 * u3 + 8 * u4 - 3 * u5);
        a.root += kx * off.x0 + kv * off.v0;
        for (size_t j = 0; j < a.rotations.size(); ++j)
            a.rotations[j] = glm::normalize(from_rotation_vector(kx * off.rx0[j]) * a.rotations[j]);
    }

    void render(Motion& out, const SynthesisReport& report) {
        std::vector<Fitted> fitted;
        for (size_t i = 0; i < steps_.size(); ++i) fitted.push_back(fit(i, report.chosen[i]));
        // A step takes over in the middle of the double support it shares with the previous one.
        for (size_t i = 1; i < fitted.size(); ++i) {
            const double from = fitted[i].plan_times[0], to = std::max(from, fitted[i - 1].plan_times[3]);
            fitted[i].switch_time = 0.5 * (from + to);
        }
        const size_t nj = size_t(out.joints());
        LocalPose a;
        Offset off;
        size_t i = 0;
        for (int f = 0; f < out.frames(); ++f) {
            const double t = f * out.frame_time;
            bool switched = false;
            while (i + 1 < fitted.size() && fitted[i + 1].switch_time <= t) ++i, switched = true;
            if (switched && f > 0) start_offset(out, f, fitted[i], off);
            pose_at(fitted[i], t, a);
            apply_offset(off, t, a);
            out.root_positions[size_t(f)] = a.root;
            std::copy(a.rotations.begin(), a.rotations.end(), out.rotations.begin() + std::ptrdiff_t(size_t(f) * nj));
        }
    }

    const DancerFootplan& plan_;
    const StepDatabase& db_;
    const SynthesisOptions& o_;
    std::array<double, StepParams::size> weights_;
    std::vector<char> allowed_;
    std::vector<Footstep> steps_;
    const Skeleton* skeleton_ = nullptr;
    std::map<int, std::unique_ptr<ExampleClip>> clips_;
    LocalPose n1_, n2_;  // scratch poses of the blend
};

} // namespace

void SynthesisOptions::validate() const {
    auto fail = [](const char* field, double value, const char* expected) {
        char shown[32];
        std::snprintf(shown, sizeof shown, "%g", value);
        throw Error(std::string("synthesize: ") + field + " " + shown + " (expected " + expected + ")");
    };
    if (!(fps > 0 && fps <= 1000)) fail("fps", fps, "frames per second, 0 < fps <= 1000");
    if (candidates < 1 || candidates > 1000) fail("candidates", candidates, "an integer from 1 to 1000");
    const std::pair<const char*, double> weights[] = {{"continuity", continuity},       {"variety", variety},
                                                      {"timing_weight", timing_weight}, {"fit_weight", fit_weight},
                                                      {"min_clearance", min_clearance}, {"repetition", repetition}};
    for (const auto& [field, value] : weights)
        if (!(value >= 0)) fail(field, value, "a number, 0 or more");
    if (!(max_stretch >= 1)) fail("max_stretch", max_stretch, "a number, 1 or more");
    if (!(max_squeeze >= 1)) fail("max_squeeze", max_squeeze, "a number, 1 or more");
    if (!(blend_time >= 0 && blend_time <= 5)) fail("blend_time", blend_time, "seconds from 0 to 5");
}

Motion synthesize(const DancerFootplan& plan, const StepDatabase& db, const SynthesisOptions& o, SynthesisReport* report) {
    o.validate();
    if (db.size() == 0) throw Error("synthesize: the step database is empty (expected example steps)");
    if (!(plan.duration >= 0) || plan.duration > 24 * 3600)
        throw Error("synthesize: footplan duration " + std::to_string(plan.duration) + " s (expected 0 to 24 hours)");
    SynthesisReport local;
    SynthesisReport& r = report ? *report : local;
    r = SynthesisReport{};
    Synthesizer s(plan, db, o);
    return s.run(r);
}

} // namespace duet::stepspace
