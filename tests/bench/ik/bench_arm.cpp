// Arm solves per second on one core (plugins/ik/arm.h), without and with joint limits (and a
// hand goal), and ik.hands (plugins/ik/hands.h) on a 3-minute duet at 60 fps.
// Goals (issue 16): >= 3 million/s without limits, >= 0.5 million/s with limits and hand
// orientation; ik.hands for 3 minutes at 60 fps in <= 50 ms.
#include <benchmark/benchmark.h>

#include "arm.h"
#include "hands.h"
#include "swivel_limits.h"

#include "duet/builtin_skeleton.h"
#include "duet/joints.h"

#include "duet/random.h"

#include <cmath>
#include <numbers>
#include <vector>

using namespace duet;
using namespace duet::ik;

namespace {

double uniform(duet::Random& r, double lo, double hi) { return lo + (hi - lo) * r.uniform(); }

glm::dvec3 unit(duet::Random& r) {
    double z = uniform(r, -1, 1), a = uniform(r, -3.14159, 3.14159), s = std::sqrt(1 - z * z);
    return {s * std::cos(a), s * std::sin(a), z};
}

ArmLimits human_limits() {
    ArmLimits l;  // roughly a human right arm in a torso frame with X down the arm at rest
    l.shoulder.on = true;
    l.shoulder.z = {-1.0, 2.6};
    l.shoulder.y = {-1.4, 1.4};
    l.shoulder.x = {-1.5, 1.5};
    l.elbow_min = 0.05;
    l.elbow_max = 2.6;
    l.wrist.on = true;
    l.wrist.z = {-1.2, 1.2};
    l.wrist.y = {-0.5, 0.5};
    l.wrist.x = {-1.4, 1.4};
    return l;
}

// Random targets in front of and around a shoulder at the origin (arm 30 + 27 cm).
std::vector<ArmProblem> problems(const ArmLimits* limits, bool clamped_only) {
    duet::Random r(99);
    std::vector<ArmProblem> out;
    while (out.size() < 4096) {
        ArmProblem p;
        p.upper = 30;
        p.lower = 27;
        p.target = uniform(r, 5, 56) * unit(r);
        p.swivel = uniform(r, -3.1, 3.1);
        p.limits = limits;
        if (limits) {
            p.has_hand_goal = true;
            ArmProblem free = p;
            free.limits = nullptr;
            p.hand_goal = solve_arm(free).forearm * from_euler_zyx({uniform(r, -1, 1), uniform(r, -0.4, 0.4), uniform(r, -1, 1)});
            if (clamped_only && !solve_arm(p).swivel_clamped) continue;
        }
        out.push_back(p);
    }
    return out;
}

void run(benchmark::State& state, const std::vector<ArmProblem>& ps) {
    size_t i = 0;
    int clamped = 0, n = 0;
    for (auto _ : state) {
        ArmPose a = solve_arm(ps[i]);
        benchmark::DoNotOptimize(a);
        clamped += a.swivel_clamped;
        ++n;
        i = (i + 1) & (ps.size() - 1);
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["clamped_fraction"] = n ? double(clamped) / n : 0.0;
}

void BM_arm_no_limits(benchmark::State& state) {
    static const auto ps = problems(nullptr, false);
    run(state, ps);
}

void BM_arm_with_limits(benchmark::State& state) {
    static const ArmLimits lim = human_limits();
    static const auto ps = problems(&lim, false);
    run(state, ps);
}

// Only the cases where the wanted swivel is infeasible: the full interval computation every time.
void BM_arm_with_limits_all_clamped(benchmark::State& state) {
    static const ArmLimits lim = human_limits();
    static const auto ps = problems(&lim, true);
    run(state, ps);
}

// Two built-in dancers 70 cm apart, face to face, arms lowered and elbows bent, swaying a little.
Motion bench_dancer(bool partner, int frames) {
    Motion m;
    m.skeleton = builtin_skeleton();
    m.frame_time = 1.0 / 60;
    m.resize(frames);
    int arm[2] = {find_joint(m.skeleton, JointRole::LeftShoulder), find_joint(m.skeleton, JointRole::RightShoulder)};
    int elbow[2] = {find_joint(m.skeleton, JointRole::LeftElbow), find_joint(m.skeleton, JointRole::RightElbow)};
    for (int f = 0; f < frames; ++f) {
        double t = f * m.frame_time, sway = 0.2 * std::sin(2 * std::numbers::pi * 0.5 * t + partner);
        m.root_positions[f] = glm::dvec3(0, 95, partner ? 70 : 0);
        m.rotation(f, 0) = partner ? glm::angleAxis(std::numbers::pi, glm::dvec3(0, 1, 0)) : glm::dquat(1, 0, 0, 0);
        for (int s = 0; s < 2; ++s) {
            double sx = s == 0 ? 1 : -1;
            m.rotation(f, arm[s]) = glm::angleAxis(-sx * (1.0 + sway), glm::dvec3(0, 0, 1));
            m.rotation(f, elbow[s]) = glm::angleAxis(-sx * 1.0, glm::dvec3(0, 1, 0));
        }
    }
    return m;
}

// All four hands joined all the time: the most work ik.hands can have.
void BM_hands_3_minutes(benchmark::State& state) {
    const int frames = 3 * 60 * 60;
    static const Motion leader0 = bench_dancer(false, frames), partner0 = bench_dancer(true, frames);
    PlanKeys keys;
    for (DancerKeys* d : {&keys.leader, &keys.partner})
        for (auto& hand : d->hand) add_span(hand, -1, frames / 60.0 + 1, "Opposite");
    int solves = 0;
    for (auto _ : state) {
        state.PauseTiming();
        Motion l = leader0, p = partner0;
        state.ResumeTiming();
        HandsReport r = join_hands(l, p, keys, HandsOptions{});
        solves += r.solved_arms;
        benchmark::DoNotOptimize(r);
    }
    state.SetItemsProcessed(solves);
    state.SetLabel("items = arm solves inside ik.hands");
}

} // namespace

BENCHMARK(BM_hands_3_minutes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_arm_no_limits);
BENCHMARK(BM_arm_with_limits);
BENCHMARK(BM_arm_with_limits_all_clamped);
