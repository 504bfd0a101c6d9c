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
        for (size_t i = 0; i < steps_.size(); ++i) {
            const Footstep& fs = steps_[i];
            std::vector<StepMatch> near = nearest(params_of(fs), fs.foot);
            if (near.empty())
                throw Error(std::string("synthesize: no example step of the ") + foot_name(fs.foot) + " foot for " + plan_.dancer +
                            " in the database (expected clips with steps of both feet)");
            if (i == 0) {
                skeleton_ = &db_.motion(db_.steps()[size_t(near.front().step)].clip)->skeleton;
                report.chosen.push_back({near.front().step, near.front().distance, 0});
            } else {
                std::vector<double> cost(near.size()), mismatch(near.size());
                double best = 1e300;
                for (size_t c = 0; c < near.size(); ++c) {
                    const Step& s = db_.steps()[size_t(near[c].step)];
                    clip(s.clip).sample(0.5 * (s.start + s.lift_off) * clip_dt(s), s.mirrored, pose);
                    mismatch[c] = pose_mismatch(prev_pose, pose);
                    cost[c] = near[c].distance + o_.continuity * mismatch[c];
                    best = std::min(best, cost[c]);
                }
                std::vector<size_t> pool;
                for (size_t c = 0; c < near.size(); ++c)
                    if (cost[c] <= best * (1 + o_.variety) + 1e-12) pool.push_back(c);
                const size_t pick = pool.size() > 1 ? pool[rng.below(uint32_t(pool.size()))] : pool.front();
                report.chosen.push_back({near[pick].step, near[pick].distance, mismatch[pick]});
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
        // The example's touch-down: where its foot came to rest, which detection can place late.
        const int touch = std::max(s.lift_off, c.rest_onset(s.touch_down, s.mirrored ? other_foot(s.foot) : s.foot));
        const double e[4] = {s.start * dt, s.lift_off * dt, touch * dt, s.end * dt};
        std::copy(p, p + 4, f.plan_times);
        std::copy(e, e + 4, f.example_times);
        return f;
    }

    // The aligned pose of a fitted step at plan time t.
    void pose_at(const Fitted& f, double t, LocalPose& out) {
        const Step& s = *f.example;
        clip(s.clip).sample(warp_time(f.plan_times, f.example_times, t, o_.max_stretch), s.mirrored, out);
        const glm::dvec3 offset = skeleton_->joints[0].offset;
        out.root = f.align.apply(out.root + offset) - offset;
        out.rotations[0] = f.align.rotation() * out.rotations[0];
    }

    void render(Motion& out, const SynthesisReport& report) {
        std::vector<Fitted> fitted;
        for (size_t i = 0; i < steps_.size(); ++i) fitted.push_back(fit(i, report.chosen[i]));
        const size_t nj = size_t(out.joints());
        LocalPose a, b;
        size_t i = 0;
        for (int f = 0; f < out.frames(); ++f) {
            const double t = f * out.frame_time;
            // The latest step already started (the first one before any has).
            while (i + 1 < fitted.size() && fitted[i + 1].plan_times[0] <= t) ++i;
            pose_at(fitted[i], t, a);
            // Still inside the previous step's stance after touch-down: crossfade from it.
            if (i > 0 && t < fitted[i - 1].plan_times[3]) {
                const double from = fitted[i].plan_times[0], to = fitted[i - 1].plan_times[3];
                const double w = smoothstep((t - from) / (to - from));
                pose_at(fitted[i - 1], t, b);
                a.root = glm::mix(b.root, a.root, w);
                for (size_t j = 0; j < nj; ++j) {
                    glm::dquat q = a.rotations[j];
                    if (glm::dot(b.rotations[j], q) < 0) q = -q;
                    a.rotations[j] = glm::normalize(glm::slerp(b.rotations[j], q, w));
                }
            }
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
};

} // namespace

Motion synthesize(const DancerFootplan& plan, const StepDatabase& db, const SynthesisOptions& o, SynthesisReport* report) {
    if (!(o.fps > 0 && o.fps <= 1000)) throw Error("synthesize: fps " + std::to_string(o.fps) + " (expected 0 < fps <= 1000)");
    if (o.candidates < 1) throw Error("synthesize: candidates " + std::to_string(o.candidates) + " (expected 1 or more)");
    if (!(o.max_stretch >= 1)) throw Error("synthesize: max_stretch " + std::to_string(o.max_stretch) + " (expected 1 or more)");
    if (!(o.continuity >= 0) || !(o.variety >= 0) || !(o.timing_weight >= 0) || !(o.fit_weight >= 0) || !(o.min_clearance >= 0))
        throw Error("synthesize: continuity, variety, timing_weight, fit_weight and min_clearance must be 0 or more");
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
