// Feet onto the footplan (leg_plant.h).
#include "leg_plant.h"

#include "contacts.h"
#include "step_warp.h"

#include "duet/two_bone.h"

#include <algorithm>
#include <cmath>

namespace duet::stepspace {

namespace {

const glm::dvec3 kUp(0, 1, 0);
constexpr double kShiftSmoothing = 0.15;  // s: radius of the root shift's box average (twice)

// One leg in one frame, from forward kinematics of the blended motion.
struct LegFrame {
    glm::dvec3 hip, knee, ankle;
    glm::dquat parent, thigh, shin, foot;  // world orientations (parent: the hip joint's parent)
    double lowest = 0;                     // height of the lower of ankle and toe
};

// A stretch of time in which the plan holds a foot still, and the pose it is held in.
struct Plant {
    double from, to;             // seconds
    FootPlacement at;            // the footprint
    glm::dvec3 ankle;            // the held ankle
    glm::dquat foot;             // the held world orientation of the foot
    glm::dquat source;           // the motion's foot at mid-stance, which `foot` is turned from
    // A pivot (duet::pivot_steps): the foot lands `turn` radians short of the footprint's
    // heading and turns about its ball, heel up, to the footprint's heading (leg_plant.h).
    bool pivot = false;
    double turn = 0;
};

// The pose of a planted foot at time t. Up to mid-stance it is the held pose. From there on it
// keeps the motion's heel rise: when the motion's ankle-to-ball line pitches further down than
// at mid-stance (the heel coming up before the lift-off), the held foot pitches as much about
// its ball (the toe joint), which stays where it is. So the example's roll reaches the lift-off
// and the swing after it (the plant flattened it: 4 degrees of the real 20), and the foot's
// contact point never slides. The pitch is measured on the ankle-to-ball line, so the yaw and
// wobble of a captured foot stay held.
constexpr double kMaxHeelRise = 50 * M_PI / 180;
struct HeldAt {
    glm::dvec3 ankle;
    glm::dquat foot;
    glm::dvec3 spin{0.0};  // how far a pivot's turn has moved the ankle round the ball
};
double pitch_down(const glm::dvec3& v) { return std::atan2(-v.y, std::hypot(v.x, v.z)); }
HeldAt held_at(const Plant& p, const glm::dquat& motion_foot, const glm::dvec3& toe_offset, double t) {
    double rise = 0;
    if (t > 0.5 * (p.from + p.to)) rise = std::min(kMaxHeelRise, pitch_down(motion_foot * toe_offset) - pitch_down(p.source * toe_offset));
    if (p.pivot) rise = std::max(rise, kPivotHeelRise);
    HeldAt h{p.ankle, p.foot};
    const glm::dvec3 ball = p.foot * toe_offset;  // from the ankle
    const glm::dvec3 side = glm::cross(kUp, glm::dvec3(ball.x, 0, ball.z));
    if (rise > 0 && glm::length(side) > 1e-9) {
        const glm::dquat r = glm::angleAxis(rise, glm::normalize(side));
        h = {p.ankle + ball - r * ball, glm::normalize(r * p.foot)};
    }
    if (p.pivot) {
        // About the vertical through the ball: from the landing heading to the footprint's.
        const double u = smoothstep((t - p.from) / std::max(1e-6, std::min(kPivotMaxTime, p.to - p.from)));
        const glm::dquat y = glm::angleAxis(-p.turn * (1 - u), kUp);
        const glm::dvec3 b = p.ankle + ball;
        const glm::dvec3 turned = b + y * (h.ankle - b);
        h = {turned, glm::normalize(y * h.foot), turned - h.ankle};
    }
    return h;
}

// Where a foot must be at each frame: the ankle and the foot's world orientation.
struct FootTarget {
    std::vector<glm::dvec3> ankle;
    std::vector<glm::dquat> foot;
    std::vector<glm::dvec3> spin;  // HeldAt::spin, eased through the swings: the root ignores it
};

// The leg at any time: ankle and foot orientation interpolated between frames.
struct LegAt {
    glm::dvec3 ankle;
    glm::dquat foot;
};
LegAt leg_at(const std::vector<LegFrame>& leg, double dt, double t) {
    const int n = int(leg.size());
    const double f = std::clamp(t / dt, 0.0, double(n - 1));
    const int f0 = int(f), f1 = std::min(f0 + 1, n - 1);
    const double u = f - f0;
    return {glm::mix(leg[size_t(f0)].ankle, leg[size_t(f1)].ankle, u), slerp_short(leg[size_t(f0)].foot, leg[size_t(f1)].foot, u)};
}

// Length of the ankle's path over [a, b] seconds.
double path_length(const std::vector<LegFrame>& leg, double dt, double a, double b) {
    double len = 0;
    glm::dvec3 p = leg_at(leg, dt, a).ankle;
    for (int f = int(std::floor(a / dt)) + 1; f * dt < b && f < int(leg.size()); ++f) {
        if (f < 0) continue;
        len += glm::length(leg[size_t(f)].ankle - p);
        p = leg[size_t(f)].ankle;
    }
    return len + glm::length(leg_at(leg, dt, b).ankle - p);
}

// The plants of one foot from its swings in the plan: before the first lift-off, between a
// touch-down and the next lift-off, after the last touch-down.
std::vector<Plant> plants_of(const DancerFootplan& plan, Foot foot, double duration) {
    std::vector<Plant> out;
    const std::vector<bool> pivot = pivot_steps(plan);
    Plant p{0, duration, foot == Foot::Left ? plan.left : plan.right, {}, {}, {}};
    for (size_t i = 0; i < plan.steps.size(); ++i) {
        const Footstep& s = plan.steps[i];
        if (s.foot != foot) continue;
        p.to = s.lift_off;
        out.push_back(p);
        p = Plant{s.touch_down, duration, s.f1, {}, {}, {}};
        p.pivot = pivot[i];
        p.turn = pivot[i] ? pivot_floor_turn(s) : 0;
    }
    out.push_back(p);
    return out;
}

// Fills in the held pose of each plant: the foot as the motion has it at mid-stance, turned to
// the footprint's heading, with its lowest point on the ground, the ankle over the footprint.
// A pivot's footprint is its ball (pivot_ball): the held ankle is set back from it along the foot.
void hold_poses(std::vector<Plant>& plants, const std::vector<LegFrame>& leg, const glm::dvec3& toe_offset, double ground, double dt) {
    for (Plant& p : plants) {
        const glm::dquat mid = leg_at(leg, dt, 0.5 * (p.from + p.to)).foot;
        p.source = mid;
        const double turn = wrap_angle(p.at.yaw - yaw_of(mid * toe_offset));
        p.foot = glm::normalize(glm::angleAxis(turn, kUp) * mid);
        const double toe_drop = std::min(0.0, (p.foot * toe_offset).y);
        p.ankle = {p.at.x, ground - toe_drop, p.at.z};
        if (p.pivot) {
            const glm::dvec2 b = pivot_ball(p.at, p.turn, ball_reach(toe_offset));
            const glm::dvec3 ball = p.foot * toe_offset;
            p.ankle = {b.x - ball.x, p.ankle.y, b.y - ball.z};
        }
    }
}

FootTarget foot_targets(const std::vector<LegFrame>& leg, const std::vector<Plant>& plants, const glm::dvec3& toe_offset,
                        double ground, double clearance, double dt) {
    const int n = int(leg.size());
    FootTarget out;
    out.ankle.resize(size_t(n));
    out.foot.resize(size_t(n));
    out.spin.assign(size_t(n), glm::dvec3(0.0));
    size_t k = 0;
    for (int f = 0; f < n; ++f) {
        const double t = f * dt;
        while (k + 1 < plants.size() && plants[k + 1].from <= t) ++k;
        const Plant& held = plants[k];
        if (t <= held.to || k + 1 >= plants.size()) {
            const HeldAt h = held_at(held, leg[size_t(f)].foot, toe_offset, t);
            out.ankle[size_t(f)] = h.ankle;
            out.foot[size_t(f)] = h.foot;
            out.spin[size_t(f)] = h.spin;
            continue;
        }
        // In the air between plant k and k + 1.
        const Plant& next = plants[k + 1];
        // The correction moves from lift-off's to touch-down's along the foot's path, not in
        // time: a share of it per cm the motion's foot travels. In time (a smoothstep) its last
        // few per cent came in the swing's last frames, when the foot is slowly coming down, and
        // could undo that: a 1 cm rise of the correction stopped the main job's foot 20 ms
        // before its touch-down (leader step 180). Along the path, the foot moves until the
        // motion's foot stops, on the example's touch-down. A foot that hardly travels (under
        // 1 cm) takes it in time.
        const double travel = path_length(leg, dt, held.to, next.from);
        const double u = smoothstep(travel >= 1 ? path_length(leg, dt, held.to, t) / travel : (t - held.to) / (next.from - held.to));
        const LegAt lift = leg_at(leg, dt, held.to), touch = leg_at(leg, dt, next.from);
        const HeldAt from = held_at(held, lift.foot, toe_offset, held.to), to = held_at(next, touch.foot, toe_offset, next.from);
        const glm::dvec3 e0 = from.ankle - lift.ankle, e1 = to.ankle - touch.ankle;
        const glm::dquat r0 = glm::normalize(from.foot * glm::inverse(lift.foot)), r1 = glm::normalize(to.foot * glm::inverse(touch.foot));
        out.ankle[size_t(f)] = leg[size_t(f)].ankle + (1 - u) * e0 + u * e1;
        out.foot[size_t(f)] = glm::normalize(slerp_short(r0, r1, u) * leg[size_t(f)].foot);
        out.spin[size_t(f)] = (1 - u) * from.spin + u * to.spin;
    }
    // Swings that stay too low get a bump.
    for (size_t p = 0; p + 1 < plants.size(); ++p) {
        const int a = std::max(0, int(std::ceil(plants[p].to / dt))), b = std::min(n - 1, int(std::floor(plants[p + 1].from / dt)));
        double highest = -1e300;
        for (int f = a; f <= b; ++f)
            highest = std::max(highest, out.ankle[size_t(f)].y + std::min(0.0, (out.foot[size_t(f)] * toe_offset).y) - ground);
        const double span = plants[p + 1].from - plants[p].to;
        if (b < a || highest >= clearance || !(span > 0)) continue;
        for (int f = a; f <= b; ++f) {
            // 27/4 u (1 - u)² over the swing, u from 0 to 1: up briskly (highest a third into
            // the swing, so footstep detection sees it leave), down gently, reaching the floor
            // at rest. The 1 - w^6 it replaces slammed the feet down at 55 cm/s (real: 13).
            const double u = std::clamp((f * dt - plants[p].to) / span, 0.0, 1.0);
            out.ankle[size_t(f)].y += (clearance - highest) * 6.75 * u * (1 - u) * (1 - u);
        }
    }
    return out;
}

// Each value becomes the largest within `r` frames, then a box average of radius r/2 twice:
// the result is smooth and never below the input.
std::vector<double> smooth_upper(const std::vector<double>& v, int r) {
    const int n = int(v.size());
    std::vector<double> dil(v.size()), tmp(v.size());
    for (int f = 0; f < n; ++f) {
        double m = 0;
        for (int g = std::max(0, f - r); g <= std::min(n - 1, f + r); ++g) m = std::max(m, v[size_t(g)]);
        dil[size_t(f)] = m;
    }
    const int h = std::max(1, r / 2);
    for (int pass = 0; pass < 2; ++pass) {
        for (int f = 0; f < n; ++f) {
            double sum = 0;
            int cnt = 0;
            for (int g = f - h; g <= f + h; ++g, ++cnt) sum += dil[size_t(std::clamp(g, 0, n - 1))];
            tmp[size_t(f)] = sum / cnt;
        }
        dil.swap(tmp);
    }
    for (int f = 0; f < n; ++f) dil[size_t(f)] = std::max(dil[size_t(f)], v[size_t(f)]);
    return dil;
}

// A box average of radius r, twice (ends held): a cheap low-pass of about r / 1.2 frames' sigma.
template <class T> std::vector<T> box_twice(std::vector<T> v, int r) {
    const int n = int(v.size());
    std::vector<T> tmp(v.size());
    for (int pass = 0; pass < 2; ++pass) {
        T sum = T(0.0);
        for (int g = -r; g <= r; ++g) sum += v[size_t(std::clamp(g, 0, n - 1))];
        for (int f = 0; f < n; ++f) {
            tmp[size_t(f)] = sum / double(2 * r + 1);
            sum += v[size_t(std::clamp(f + r + 1, 0, n - 1))] - v[size_t(std::clamp(f - r, 0, n - 1))];
        }
        v.swap(tmp);
    }
    return v;
}

} // namespace

double ball_reach(const glm::dvec3& toe_offset) { return std::hypot(toe_offset.x, toe_offset.z); }

double pivot_floor_turn(const Footstep& s) { return kPivotFloorShare * foot_turn(s); }

glm::dvec2 pivot_ball(const FootPlacement& f1, double turn, double reach) {
    const glm::dvec3 d = direction_of_yaw(f1.yaw - 0.5 * turn);
    return {f1.x + reach * d.x, f1.z + reach * d.z};
}

PlantReport plant_feet(Motion& m, const DancerFootplan& plan, const PlantOptions& o) {
    PlantReport report;
    const Skeleton& sk = m.skeleton;
    const int n = m.frames();
    if (n == 0) return report;
    const double dt = m.frame_time;
    const FootJoints legs[2] = {find_foot_joints(sk, Foot::Left), find_foot_joints(sk, Foot::Right)};
    glm::dvec3 toe_offset[2];
    for (int s = 0; s < 2; ++s) {
        const Joint& ankle = sk.joints[size_t(legs[s].ankle)];
        toe_offset[s] = legs[s].toe >= 0 ? sk.joints[size_t(legs[s].toe)].offset : ankle.end_site;
    }

    // 1. The legs as the blended motion has them.
    std::vector<LegFrame> leg[2];
    leg[0].resize(size_t(n)), leg[1].resize(size_t(n));
    std::vector<double> lows;
    lows.reserve(size_t(2 * n));
    for (int f = 0; f < n; ++f) {
        const WorldPose w = m.world_pose(f);
        for (int s = 0; s < 2; ++s) {
            const FootJoints& j = legs[s];
            LegFrame& l = leg[s][size_t(f)];
            l.hip = w.positions[size_t(j.hip)], l.knee = w.positions[size_t(j.knee)], l.ankle = w.positions[size_t(j.ankle)];
            const int parent = sk.joints[size_t(j.hip)].parent;
            l.parent = parent >= 0 ? w.orientations[size_t(parent)] : glm::dquat(1, 0, 0, 0);
            l.thigh = w.orientations[size_t(j.hip)], l.shin = w.orientations[size_t(j.knee)], l.foot = w.orientations[size_t(j.ankle)];
            l.lowest = std::min(l.ankle.y, (l.ankle + l.foot * toe_offset[s]).y);
            lows.push_back(l.lowest);
        }
    }
    // The ground: where the motion's feet rest, a low percentile of their lowest points (as
    // footstep detection estimates the floor).
    std::nth_element(lows.begin(), lows.begin() + std::ptrdiff_t(lows.size() / 50), lows.end());
    const double ground = lows[lows.size() / 50];

    // 2. Where the feet must be, and how far that is from where the motion has them.
    FootTarget target[2];
    double correction_sum = 0;
    for (int s = 0; s < 2; ++s) {
        std::vector<Plant> plants = plants_of(plan, Foot(s), (n - 1) * dt);
        hold_poses(plants, leg[s], toe_offset[s], ground, dt);
        target[s] = foot_targets(leg[s], plants, toe_offset[s], ground, o.min_clearance, dt);
        for (const Plant& p : plants) {
            const int a = std::max(0, int(std::ceil(p.from / dt - 1e-9))), b = std::min(n - 1, int(std::floor(p.to / dt + 1e-9)));
            if (b < a) continue;
            double worst = 0;
            for (int f = a; f <= b; ++f) worst = std::max(worst, glm::length(target[s].ankle[size_t(f)] - leg[s][size_t(f)].ankle));
            ++report.plants;
            correction_sum += worst;
            report.correction_max_cm = std::max(report.correction_max_cm, worst);
        }
    }
    if (report.plants > 0) report.correction_mean_cm = correction_sum / report.plants;

    // 3. The root follows the feet's mean horizontal correction, and drops where a leg cannot reach.
    std::vector<glm::dvec2> shift(static_cast<size_t>(n));
    std::vector<double> drop(size_t(n), 0.0);
    double l1[2], l2[2];
    for (int s = 0; s < 2; ++s) {
        l1[s] = glm::length(sk.joints[size_t(legs[s].knee)].offset);
        l2[s] = glm::length(sk.joints[size_t(legs[s].ankle)].offset);
    }
    for (int f = 0; f < n; ++f) {
        glm::dvec2 c(0.0);
        for (int s = 0; s < 2; ++s) {
            // A pivot's heel swinging round its ball does not carry the hips with it.
            const glm::dvec3 d = target[s].ankle[size_t(f)] - target[s].spin[size_t(f)] - leg[s][size_t(f)].ankle;
            c += 0.5 * glm::dvec2(d.x, d.z);
        }
        shift[size_t(f)] = c;
    }
    // The shift follows the corrections low-passed: a swing whose example lands 20 cm off its
    // footprint changes the mean correction by 10 cm within the swing's tenth of a second, a
    // lurch of the pelvis (2000 cm/s²); the legs absorb the difference (and the drop below
    // lets them reach).
    shift = box_twice(shift, std::max(1, int(std::lround(kShiftSmoothing / dt))));
    for (int f = 0; f < n; ++f) {
        const glm::dvec2& c = shift[size_t(f)];
        for (int s = 0; s < 2; ++s) {
            const LegFrame& l = leg[s][size_t(f)];
            const glm::dvec3& goal = target[s].ankle[size_t(f)];
            const double reach = 0.995 * (l1[s] + l2[s]);
            const double h = glm::length(glm::dvec2(goal.x, goal.z) - glm::dvec2(l.hip.x + c.x, l.hip.z + c.y));
            const double dy = l.hip.y - goal.y;
            const double need = h >= reach ? dy : dy - std::sqrt(reach * reach - h * h);
            drop[size_t(f)] = std::max(drop[size_t(f)], need);
        }
    }
    // The drop eases in and out over 0.18 s either side: over 0.12 s, the long strides of the
    // place changes (enchufla, cross-body lead) and the diagonal dipped the hips sharply enough
    // to take the built-in duet's hips acceleration p99 over 1050 cm/s^2 (seed 11, 128 beats:
    // 1056 -> 1027; seed 3 909 -> 867); wider (0.24) gained nothing more.
    drop = smooth_upper(drop, std::max(1, int(std::lround(0.18 / dt))));

    // 4. Two-bone IK per leg and frame.
    const size_t nj = size_t(m.joints());
    for (int f = 0; f < n; ++f) {
        const glm::dvec3 move(shift[size_t(f)].x, -drop[size_t(f)], shift[size_t(f)].y);
        report.max_drop = std::max(report.max_drop, drop[size_t(f)]);
        m.root_positions[size_t(f)] += move;
        for (int s = 0; s < 2; ++s) {
            const LegFrame& l = leg[s][size_t(f)];
            const glm::dvec3 hip = l.hip + move, knee = l.knee + move;
            const glm::dvec3& goal = target[s].ankle[size_t(f)];
            const glm::dquat& foot = target[s].foot[size_t(f)];
            const glm::dvec3 front = direction_of_yaw(yaw_of(foot * toe_offset[s]));
            const glm::dvec3 pole = knee + (knee - 0.5 * (hip + goal)) + 10.0 * front;
            const TwoBoneResult ik = solve_two_bone(hip, l1[s], l2[s], goal, pole);
            report.max_miss = std::max(report.max_miss, glm::length(ik.end - goal));
            const TwoBoneAim aim = aim_two_bone(l.knee - l.hip, l.ankle - l.knee, l.thigh, l.shin, hip, ik);
            const glm::dquat& thigh = aim.upper;
            const glm::dquat& shin = aim.lower;
            const FootJoints& j = legs[s];
            m.rotations[size_t(f) * nj + size_t(j.hip)] = glm::normalize(glm::inverse(l.parent) * thigh);
            m.rotations[size_t(f) * nj + size_t(j.knee)] = glm::normalize(glm::inverse(thigh) * shin);
            m.rotations[size_t(f) * nj + size_t(j.ankle)] = glm::normalize(glm::inverse(shin) * foot);
        }
    }
    return report;
}

} // namespace duet::stepspace
