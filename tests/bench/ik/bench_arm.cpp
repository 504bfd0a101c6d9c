// Arm solves per second on one core (plugins/ik/arm.h), without and with joint limits.
// Goal (issue): >= 3 million/s without limits, >= 0.3 million/s with.
#include <benchmark/benchmark.h>

#include "arm.h"
#include "swivel_limits.h"

#include "duet/random.h"

#include <cmath>
#include <vector>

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

} // namespace

BENCHMARK(BM_arm_no_limits);
BENCHMARK(BM_arm_with_limits);
BENCHMARK(BM_arm_with_limits_all_clamped);
