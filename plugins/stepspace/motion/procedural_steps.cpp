// The procedural step model (procedural_steps.h).
#include "procedural_steps.h"

#include "steps.h"

#include "duet/builtin_skeleton.h"
#include "duet/error.h"
#include "duet/random.h"
#include "duet/two_bone.h"

#include <algorithm>
#include <cmath>

namespace duet::stepspace {

namespace {

constexpr double kDeg = M_PI / 180.0;
const std::vector<Channel> kRot{Channel::Zrotation, Channel::Yrotation, Channel::Xrotation};
const glm::dvec3 kUp(0, 1, 0);

// Bone lengths (cm) of the built-in skeleton (duet/builtin_skeleton.h).
constexpr double kThigh = builtin::kThigh, kShin = builtin::kShin, kAnkleHeight = builtin::kAnkleHeight,
                 kHipDrop = builtin::kHipDrop, kHipSide = builtin::kHipSide;

glm::dquat about(const glm::dvec3& axis, double radians) { return glm::angleAxis(radians, axis); }

// The world orientation that turns the skeleton's rest facing (+Z) to face `yaw`.
glm::dquat facing(double yaw) { return about(kUp, yaw + M_PI / 2); }

// Zero-phase exponential smoothing (forward then backward), for pelvis paths. `alpha` is the
// per-frame gain at 30 fps; other frame rates get the gain with the same time constant, so a
// clip made at 60 fps moves as the 30 fps one does (not with half the smoothing).
void smooth(std::vector<double>& v, double alpha, double fps) {
    alpha = 1 - std::pow(1 - alpha, 30.0 / fps);
    for (size_t i = 1; i < v.size(); ++i) v[i] = v[i - 1] + alpha * (v[i] - v[i - 1]);
    for (size_t i = v.size(); i-- > 1;) v[i - 1] = v[i] + alpha * (v[i - 1] - v[i]);
}

// A rotation taking the rest basis (bone b0, front f0) onto (b, f); f need not be unit or
// exactly perpendicular to b.
glm::dquat basis_rotation(glm::dvec3 b0, glm::dvec3 f0, glm::dvec3 b, glm::dvec3 f) {
    auto frame = [](glm::dvec3 bone, glm::dvec3 front) {
        bone = glm::normalize(bone);
        front = glm::normalize(front - glm::dot(front, bone) * bone);
        return glm::dmat3(bone, front, glm::cross(bone, front));
    };
    const glm::dmat3 rest = frame(b0, f0), target = frame(b, f);
    return glm::normalize(glm::quat_cast(target * glm::transpose(rest)));
}

// The salsa body's figures. Targets marked "CMU" were measured on the CMU salsa couples with
// scripts/naturalness.lua (pairs 01-08, both dancers pooled; definitions in its --help); the
// model's own amplitudes are set so that its clips, danced by the main job, come out near them.
namespace figure {
// Hips down-up per step: CMU 2.1 cm peak-to-peak between successive touch-downs. Together with
// the lowering where a leg must reach, 1.8 gives the main job 1.8-1.9 cm per step (seeds 3, 7,
// 11) and a hips vertical kinetic energy nearer the CMU leaders' (2.2 gave 2.1 cm but about
// twice their mean squared vertical speed, and a higher FID_k).
constexpr double kBob = 1.8;
// When in the beat the hips are lowest (beats after the touch-down): each dancer's own, and
// drifting from step to step. The CMU couples' two hips' vertical velocities correlate at 0.14
// (mean over 2 s windows, pairs 01-08), at no lag above 0.2: each bobs in their own time. One
// lag for both (0.15) made the built-in couple bob in step (0.74 in the main job, seed 7, and
// about 9 of its FID_i of 18.4); 0.2 beats apart it measures 0.15-0.18. Both lags stay near the
// touch-down, where the legs' own lowering for reach falls: lags further from it (0.34 for the
// follower) summed to a lumpier path, hips acceleration p99 over 1050 cm/s^2 on seed 11.
// kBobLagDrift is the per-step spread, eased from beat to beat (more, 0.12, raised FID_k).
constexpr double kBobLagLeader = 0.25, kBobLagFollower = 0.05, kBobLagDrift = 0.04;
// Hips over the support foot: CMU hips lateral offset from the ankle midpoint, amplitude 5.7 cm.
// The pelvis moves this fraction of the way from the midpoint to the weighted foot.
constexpr double kWeightShift = 0.6;
// Cuban hip: CMU pelvis yaw against the feet, amplitude 17.3 deg; the hip line rolls with it.
constexpr double kHipYaw = 15 * kDeg, kHipRoll = 6 * kDeg;
// Chest against the pelvis (counter-rotation): the chest turns back this share of the hip yaw.
constexpr double kChestCounter = 0.5;
// Trunk tilt: CMU hips->chest amplitude 3.9 deg forward, 4.2 deg to the side.
constexpr double kTiltForward = 3.5 * kDeg, kTiltSide = 4 * kDeg, kLean = 3 * kDeg;
// Heel-toe roll: CMU ankle->toe pitch amplitude 20.7 deg. The model rolls only while the foot
// is in the air (planted feet stay flat: the known contacts, and the synthesis's leg plant holds
// a planted foot at one orientation). The toe-off (heel up, the toes bent and flat) takes the
// ankle's rise at first and hands it to the ball by kToeOffShare (toe_off_pitch), at most
// kToeOff; in a half-beat swing with a 5 cm rise it peaks near 20 deg. The old toe-off, 45 deg
// on top of the swing arc, lifted the ankle 10 cm in 0.07 s: the main job measured a roll of 8.5
// deg but knees over twice the real p99 acceleration after every lift-off (17.9 % spike frames,
// seed 7); now 4.3 deg and 12.8 %. No heel strike (toe up) before the landing: a foot that
// flattens in the last frames of a swing slaps its toe down at touch-down; a real heel strike
// flattens after the touch-down, which a foot held flat while planted cannot do.
constexpr double kToeOff = 45 * kDeg, kToeOffHold = 0.2, kToeOffShare = 0.6;
// Feet touch down still moving down a little: CMU landing speed, vertical median 12.6 cm/s.
constexpr double kLandingSpeed = 12.6;
// Feet glide in: CMU landing speed, horizontal median 24.5 cm/s over the 3 frames before the
// touch-down. The swing covers its distance by kTravelShare of the swing and glides the rest
// at kGlideSpeed (above the 15 cm/s under which a foot near the floor counts as planted, so the
// touch-down is the model's, not the end of the fast travel); the lift arc is over by kArcShare,
// after which the foot only settles at kLandingSpeed. (The old swing eased in over the whole
// swing: the main job measured 54-55 / 62-67 cm/s vertical / horizontal, now 25-26 / 36-37,
// seeds 3, 7, 11; the clips made at 60 fps measure 7 / 25 on their own.)
constexpr double kGlideSpeed = 22, kTravelShare = 0.65, kArcShare = 0.75;
// Elbows: CMU median 98 deg (never locked straight); a bend of 80 deg leaves 100 deg.
constexpr double kElbowBend = 80 * kDeg, kElbowSwing = 12 * kDeg;
// Free arms: CMU wrist speed relative to the chest, median 58 cm/s.
constexpr double kArmSwing = 16 * kDeg;
}  // namespace figure

// How one dancer carries the figures: amplitudes as factors of the figures above, an arm
// carriage and phases, drawn from a style seed. Two seeds, two people.
struct Style {
    uint64_t seed = 0;
    double bob = 1, shift = 1, hip = 1, tilt = 1, roll = 1, arms = 1;
    double arm_down = 70 * kDeg;   // upper arm below the T-pose (70 = hanging close to the body)
    double arm_forward = 10 * kDeg;
    double elbow = figure::kElbowBend;
    double phase = 0;              // of the trunk and arm oscillations, radians
    double bob_lag = figure::kBobLagLeader;  // beats from a touch-down to the hips' lowest point
};

// A uniform number in [-1, 1] that depends only on (seed, index, channel): per-step variation.
double jitter(uint64_t seed, int64_t index, int channel) {
    Random r(seed * 0x9E3779B97F4A7C15ULL + uint64_t(index) * 1000003ULL + uint64_t(channel) * 7919ULL);
    return 2 * r.uniform() - 1;
}

Style make_style(uint64_t seed, bool follower) {
    Style s;
    s.seed = seed;
    auto vary = [&](int channel, double spread) { return 1 + spread * jitter(seed, -1, channel); };
    s.bob = vary(0, 0.15), s.shift = vary(1, 0.1), s.hip = vary(2, 0.15), s.tilt = vary(3, 0.2);
    s.roll = vary(4, 0.2), s.arms = vary(5, 0.2);
    s.phase = M_PI * jitter(seed, -1, 6);
    if (follower) {  // her own carriage: arms held higher and more forward, elbows more bent, more hip
        s.arm_down = 25 * kDeg, s.arm_forward = 45 * kDeg, s.elbow = 100 * kDeg;
        s.hip *= 1.15, s.roll *= 1.2, s.arms *= 1.2;
    }
    s.arm_down += 8 * kDeg * jitter(seed, -1, 7);
    s.elbow += 8 * kDeg * jitter(seed, -1, 8);
    s.bob_lag = (follower ? figure::kBobLagFollower : figure::kBobLagLeader) + 0.04 * jitter(seed, -1, 9);
    return s;
}

// A smooth, seeded wobble in [-1, 1] (two incommensurate sines), so that no two bars repeat.
double wobble(const Style& st, int channel, double t) {
    const double f1 = 0.37 + 0.2 * (jitter(st.seed, -2, channel) + 1), f2 = 0.91 + 0.3 * (jitter(st.seed, -3, channel) + 1);
    const double p1 = M_PI * jitter(st.seed, -4, channel), p2 = M_PI * jitter(st.seed, -5, channel);
    return 0.6 * std::sin(2 * M_PI * f1 * t + p1) + 0.4 * std::sin(2 * M_PI * f2 * t + p2);
}

// A per-beat factor 1 +- spread, eased from one beat's draw to the next.
double per_beat(const Style& st, int channel, double beats, double spread) {
    const double b = std::floor(beats);
    const double a = jitter(st.seed, int64_t(b), channel), c = jitter(st.seed, int64_t(b) + 1, channel);
    return 1 + spread * (a + smoothstep(beats - b) * (c - a));
}

// The swing of one foot, u in [0, 1] from lift-off to touch-down: the share of the way covered.
// A fast travel that eases out by kTravelShare (a quartic ease-out: it leaves quickly and slows
// down over a long tail), plus a glide whose speed rises smoothly from 0 at lift-off and stays
// at kGlideSpeed to the touch-down. `travel` is how far the foot's farthest point moves (cm),
// `seconds` the swing's duration.
double swing_progress(double u, double travel, double seconds) {
    u = std::clamp(u, 0.0, 1.0);
    // The glide: speed smoothstep(u / ramp), so its integral is ramp (s^3 - s^4 / 2) on the ramp.
    constexpr double ramp = 0.3, ramp_area = 0.5 * ramp;
    const double s = std::min(u / ramp, 1.0);
    const double glide = (u < ramp ? ramp * (s * s * s - 0.5 * s * s * s * s) : u - ramp_area) / (1 - ramp_area);
    const double share = std::clamp(figure::kGlideSpeed * seconds / ((1 - ramp_area) * std::max(travel, 1e-9)), 0.0, 0.5);
    const double v = std::min(u / figure::kTravelShare, 1.0), r = 1 - v;
    return (1 - share) * (1 - r * r * r * r * (1 + 4 * v)) + share * glide;
}
// The ankle's rise above its standing height (share of the lift): one smooth hump, over by
// kArcShare of the swing. The heel's toe-off and the ball's lift share it (toe_off_pitch), so the
// ankle, and with it the knee, follows one gentle path instead of a toe-off spike on top of an
// arc (the old model's ankle rose 10 cm in 0.07 s: knees over twice the real p99 acceleration).
double swing_height(double u) {
    u = std::clamp(u / figure::kArcShare, 0.0, 1.0);
    const double s = std::sin(M_PI * u);
    return s * s;
}
// Height (cm) of a last, slow descent onto the floor: a real foot does not hover to a stop but
// still comes down at about 13 cm/s (CMU landing speed, vertical median 12.6 cm/s) when it lands,
// so it is not at rest until the touch-down (the frame before it, 1-2 mm up, is not yet).
// u^2 (1 - u) has slope -1 at u = 1: times the speed and the swing's duration.
double landing_descent(double u, double swing_seconds) {
    u = std::clamp(u, 0.0, 1.0);
    return figure::kLandingSpeed * swing_seconds * u * u * (1 - u);
}
// How far the ankle must rise for a pitched foot to keep its sole above the floor: the ball
// (under the toe joint) for toe-off, the heel for heel strike.
double sole_raise(double pitch) {
    const glm::dquat q = glm::angleAxis(pitch, glm::dvec3(1, 0, 0));
    const glm::dvec3 heel(0, -kAnkleHeight, -3), ball(0, -kAnkleHeight, 12);
    return std::max(0.0, -std::min((q * heel).y, (q * ball).y) - kAnkleHeight);
}
// Foot pitch (positive: toe down, heel up): the toe-off. Of the ankle's rise `rise` (cm), the
// heel takes all at first (the ball stays low, the foot pitches over it), less and less from
// kToeOffHold of the swing, none from kToeOffShare on (the ball lifts instead): the foot is flat
// before it glides in, so the landing does not slap the toe down.
double toe_off_pitch(double u, double rise) {
    const double heel = rise * (1 - smoothstep((u - figure::kToeOffHold) / (figure::kToeOffShare - figure::kToeOffHold)));
    double lo = 0, hi = figure::kToeOff;  // sole_raise grows with the pitch up to kToeOff
    if (sole_raise(hi) <= heel) return hi;
    for (int i = 0; i < 40; ++i) (sole_raise(0.5 * (lo + hi)) < heel ? lo : hi) = 0.5 * (lo + hi);
    return 0.5 * (lo + hi);
}

struct FootState {
    FootPlacement at;       // planted placement (or the last one)
    FootPlacement from, to; // during a swing
    double lift_off = -1, touch_down = -1;
};

} // namespace

ProceduralClip make_procedural_clip(const std::string& name, const std::vector<PlannedStep>& plan, const ProceduralOptions& o) {
    if (!(o.fps > 0) || !(o.beat > 0) || !(o.swing > 0 && o.swing < 1))
        throw Error("procedural steps: fps, beat and swing must be positive (swing below 1)");
    ProceduralClip clip;
    clip.name = name;
    Motion& m = clip.motion;
    m.skeleton = builtin_skeleton();
    m.frame_time = 1.0 / o.fps;
    m.source = name;
    const Skeleton& sk = m.skeleton;
    const Style st = make_style(o.style_seed, o.follower);

    // 1. The foot events, one step per beat, touch-down on the beat.
    FootState feet[2];
    feet[0].at = {0, -10, 0};  // left foot 10 cm to the left (+Z is right)
    feet[1].at = {0, 10, 0};
    struct Event { int foot; FootPlacement from, to; double lift, touch; };
    std::vector<Event> events;
    FootPlacement current[2] = {feet[0].at, feet[1].at};
    for (size_t i = 0; i < plan.size(); ++i) {
        const PlannedStep& p = plan[i];
        if (p.foot != 0 && p.foot != 1) continue;
        const double touch = (o.lead_in_beats + double(i) + 1) * o.beat;
        const FootPlacement support = current[1 - p.foot];
        const FootPlacement to = from_relative(support, {p.x, p.z, wrap_angle(p.rot * kDeg)});
        events.push_back({p.foot, current[p.foot], to, touch - o.swing * o.beat, touch});
        current[p.foot] = to;
    }
    const double duration = (o.lead_in_beats + double(plan.size()) + o.lead_out_beats) * o.beat;
    const int frames = int(std::lround(duration * o.fps)) + 1;
    m.resize(frames);

    // Per frame: foot placements, heights, pitch and the weight (0 = on the left foot, 1 = right).
    std::vector<FootPlacement> foot_at[2];
    std::vector<double> foot_lift[2], foot_pitch[2], weight(size_t(frames), 0.5);
    std::vector<char> planted[2];
    for (int s = 0; s < 2; ++s) {
        foot_at[s].assign(size_t(frames), s == 0 ? feet[0].at : feet[1].at);
        foot_lift[s].assign(size_t(frames), 0.0);
        foot_pitch[s].assign(size_t(frames), 0.0);
        planted[s].assign(size_t(frames), 1);
    }
    for (int s = 0; s < 2; ++s) {
        FootPlacement at = feet[s].at;
        size_t e = 0;
        for (int f = 0; f < frames; ++f) {
            const double t = f * m.frame_time;
            while (e < events.size() && (events[e].foot != s || events[e].touch <= t - 1e-9)) {
                if (events[e].foot == s) at = events[e].to;
                ++e;
            }
            foot_at[s][size_t(f)] = at;
            if (e < events.size() && events[e].lift < t - 1e-9) {  // in the air
                const Event& ev = events[e];
                const double u = (t - ev.lift) / (ev.touch - ev.lift);
                // The farthest point of the foot (its toe, about 15 cm ahead of the ankle) moves
                // with the turn as well as with the step.
                const double travel = std::hypot(ev.to.x - ev.from.x, ev.to.z - ev.from.z) + 15 * std::abs(wrap_angle(ev.to.yaw - ev.from.yaw));
                const double sh = swing_progress(u, travel, ev.touch - ev.lift);
                foot_at[s][size_t(f)] = {ev.from.x + sh * (ev.to.x - ev.from.x), ev.from.z + sh * (ev.to.z - ev.from.z),
                                         wrap_angle(ev.from.yaw + sh * wrap_angle(ev.to.yaw - ev.from.yaw))};
                const double rise = o.lift * swing_height(u);
                foot_pitch[s][size_t(f)] = toe_off_pitch(u, rise);
                foot_lift[s][size_t(f)] = rise + landing_descent(u, ev.touch - ev.lift);
                planted[s][size_t(f)] = 0;
            }
        }
    }
    // Weight: moves onto a foot as it lands, over the first half of the next beat (the lag of a
    // real weight transfer: the pelvis follows the foot, it does not lead it).
    {
        double w = 0.5;
        size_t e = 0;
        for (int f = 0; f < frames; ++f) {
            const double t = f * m.frame_time;
            while (e < events.size() && events[e].touch <= t) ++e;
            double target = w;
            if (e > 0) {
                const Event& last = events[e - 1];
                const double u = smoothstep((t - last.touch) / (0.5 * o.beat));
                const double from = e > 1 ? (events[e - 2].foot == 1 ? 1.0 : 0.0) : 0.5;
                target = from + u * ((last.foot == 1 ? 1.0 : 0.0) - from);
            }
            if (e < events.size() && events[e].lift < t) target = events[e].foot == 1 ? 0.0 : 1.0;  // off the swinging foot
            w = target;
            weight[size_t(f)] = w;
        }
        smooth(weight, 0.35, o.fps);
    }

    // 2. The pelvis: over the weighted foot, facing between the feet, low enough to reach.
    const size_t nframes = size_t(frames);
    std::vector<double> px(nframes), pz(nframes), py(nframes), yaw(nframes);
    double prev_yaw = 0;
    for (int f = 0; f < frames; ++f) {
        const FootPlacement& l = foot_at[0][size_t(f)];
        const FootPlacement& r = foot_at[1][size_t(f)];
        const double beats = f * m.frame_time / o.beat;
        const double shift = 0.5 * figure::kWeightShift * st.shift * per_beat(st, 10, beats, 0.12);
        const double w = 0.5 + shift * 2 * (weight[size_t(f)] - 0.5);  // never fully over one foot
        px[size_t(f)] = l.x + w * (r.x - l.x);
        pz[size_t(f)] = l.z + w * (r.z - l.z);
        const double yl = prev_yaw + wrap_angle(l.yaw - prev_yaw), yr = prev_yaw + wrap_angle(r.yaw - prev_yaw);
        yaw[size_t(f)] = prev_yaw = 0.5 * (yl + yr);
    }
    smooth(px, 0.3, o.fps);
    smooth(pz, 0.3, o.fps);
    smooth(yaw, 0.3, o.fps);
    // Height: the standing height, lowered where a leg could not reach its foot, then the knees'
    // down-up on every beat (lowest just after the touch-down, as the knee takes the weight).
    const double reach = 0.985 * (kThigh + kShin);
    for (int f = 0; f < frames; ++f) {
        double h = kAnkleHeight + kHipDrop + 0.955 * (kThigh + kShin);
        for (int s = 0; s < 2; ++s) {
            const glm::dvec3 side = glm::dvec3(std::sin(yaw[size_t(f)]), 0, std::cos(yaw[size_t(f)])) * (s == 0 ? -kHipSide : kHipSide);
            const double dx = foot_at[s][size_t(f)].x - (px[size_t(f)] + side.x), dz = foot_at[s][size_t(f)].z - (pz[size_t(f)] + side.z);
            const double horiz2 = dx * dx + dz * dz;
            const double vmax = std::sqrt(std::max(0.0, reach * reach - horiz2));
            h = std::min(h, kAnkleHeight + foot_lift[s][size_t(f)] + kHipDrop + vmax);
        }
        py[size_t(f)] = h;
    }
    // Smoothing may only lower it (so every leg still reaches): a running minimum, then smooth.
    {
        std::vector<double> low = py;
        const int r = std::max(1, int(o.fps * 0.1));
        for (int f = 0; f < frames; ++f)
            for (int g = std::max(0, f - r); g <= std::min(frames - 1, f + r); ++g) low[size_t(f)] = std::min(low[size_t(f)], py[size_t(g)]);
        std::vector<double> sm = low;
        smooth(sm, 0.4, o.fps);
        for (int f = 0; f < frames; ++f) py[size_t(f)] = std::min(sm[size_t(f)], py[size_t(f)]);
    }
    // The down-up only lowers the hips, so the legs still reach; it fades in over the first beat.
    const double first_touch = events.empty() ? 0 : events.front().touch, last_touch = events.empty() ? 0 : events.back().touch;
    for (int f = 0; f < frames; ++f) {
        const double t = f * m.frame_time, beats = t / o.beat;
        const double dancing = smoothstep((t - first_touch + o.beat) / o.beat) * smoothstep((last_touch + o.beat - t) / o.beat);
        const double bob = figure::kBob * st.bob * per_beat(st, 11, beats, 0.15) * dancing;
        const double lag = st.bob_lag + per_beat(st, 13, beats, figure::kBobLagDrift) - 1;
        py[size_t(f)] -= bob * 0.5 * (1 + std::cos(2 * M_PI * (beats - lag)));
    }

    // 3. Joint rotations per frame.
    const int hips = sk.index("Hips"), lowerback = sk.index("LowerBack"), neck = sk.index("Neck");
    const FootJoints legs[2] = {find_foot_joints(sk, Foot::Left), find_foot_joints(sk, Foot::Right)};
    const int arm[2] = {sk.index("LeftArm"), sk.index("RightArm")};
    const int forearm[2] = {sk.index("LeftForeArm"), sk.index("RightForeArm")};
    const glm::dvec3 lateral(1, 0, 0), forward(0, 0, 1);
    for (int f = 0; f < frames; ++f) {
        const double t = f * m.frame_time, beats = t / o.beat;
        const double sway = (weight[size_t(f)] - 0.5) * 2;  // -1 on the left foot, +1 on the right
        // Cuban hip: the pelvis rolls and twists over the weighted leg; the spine takes the roll
        // back and turns the chest against the hips.
        const double hip = st.hip * per_beat(st, 12, beats, 0.15);
        const double roll = -figure::kHipRoll * st.roll * sway, twist = figure::kHipYaw * hip * sway;
        const glm::dquat pelvis = about(kUp, twist) * about(forward, roll);
        const glm::dquat hips_q = facing(yaw[size_t(f)]) * pelvis;
        m.root_positions[size_t(f)] = {px[size_t(f)], py[size_t(f)], pz[size_t(f)]};
        m.rotation(f, hips) = hips_q;
        // The trunk tilts (at the lower back, so the whole hips->chest line leans): forward with
        // the knees' down-up, sideways over the weighted leg, with a seeded wobble; the neck takes
        // half of it back so the head stays nearer level.
        // (The synthesis's blending keeps about 60 % of an example's tilt: hence the factors.)
        const double tilt_fwd = figure::kLean + st.tilt * (figure::kTiltForward * std::sin(2 * M_PI * beats + st.phase) * 1.1 +
                                                          figure::kTiltForward * 0.7 * wobble(st, 20, t));
        const double tilt_side = st.tilt * (figure::kTiltSide * -sway * 1.3 + figure::kTiltSide * 0.6 * wobble(st, 21, t));
        const glm::dquat tilt = about(lateral, tilt_fwd) * about(forward, tilt_side);
        m.rotation(f, lowerback) = glm::inverse(pelvis) * about(kUp, -figure::kChestCounter * twist) * tilt;
        m.rotation(f, neck) = about(lateral, -0.5 * tilt_fwd) * about(forward, -0.5 * tilt_side);

        const glm::dvec3 root(px[size_t(f)], py[size_t(f)], pz[size_t(f)]);
        for (int s = 0; s < 2; ++s) {
            const FootJoints& leg = legs[s];
            const FootPlacement& at = foot_at[s][size_t(f)];
            const glm::dvec3 hip_at = root + hips_q * sk.joints[size_t(leg.hip)].offset;  // the HipJoint has no rotation
            const glm::dvec3 ankle(at.x, kAnkleHeight + foot_lift[s][size_t(f)], at.z);
            const glm::dvec3 front = direction_of_yaw(at.yaw);
            const TwoBoneResult ik = solve_two_bone(hip_at, kThigh, kShin, ankle, 0.5 * (hip_at + ankle) + 40.0 * front);
            const glm::dquat thigh_w = basis_rotation({0, -1, 0}, {0, 0, 1}, ik.middle - hip_at, front);
            const glm::dquat shin_w = basis_rotation({0, -1, 0}, {0, 0, 1}, ik.end - ik.middle, front);
            const double pitch = foot_pitch[s][size_t(f)];
            const glm::dquat foot_w = facing(at.yaw) * about(lateral, pitch);
            m.rotation(f, leg.hip) = glm::inverse(hips_q) * thigh_w;
            m.rotation(f, leg.knee) = glm::inverse(thigh_w) * shin_w;
            m.rotation(f, leg.ankle) = glm::inverse(shin_w) * foot_w;
            // Toe-off: the toes bend up and stay flat on the floor while the heel rises.
            if (leg.toe >= 0) m.rotation(f, leg.toe) = about(lateral, -std::max(0.0, pitch));
        }
        // Free arms: bent at the elbow, swinging against the opposite foot, with a seeded wobble.
        for (int s = 0; s < 2; ++s) {
            const double side = s == 0 ? 1 : -1;
            const FootPlacement other = relative_to({px[size_t(f)], pz[size_t(f)], yaw[size_t(f)]}, foot_at[1 - s][size_t(f)]);
            const double swing = st.arms * (std::clamp(other.x / 25.0, -1.0, 1.0) * figure::kArmSwing +
                                            0.5 * figure::kArmSwing * wobble(st, 30 + s, t));
            const double bend = st.elbow + st.arms * figure::kElbowSwing * (0.6 * std::sin(M_PI * beats + st.phase + s) + 0.4 * wobble(st, 32 + s, t));
            m.rotation(f, arm[s]) = about(lateral, -st.arm_forward - swing) * about(forward, -side * st.arm_down);
            m.rotation(f, forearm[s]) = about(kUp, -side * bend);
        }
    }

    // 4. The truth: contacts where the model holds a foot planted.
    for (int s = 0; s < 2; ++s)
        for (int f = 0; f < frames;) {
            if (!planted[s][size_t(f)]) { ++f; continue; }
            int g = f;
            while (g < frames && planted[s][size_t(g)]) ++g;
            Contact c;
            c.foot = Foot(s);
            c.first = f;
            c.last = g - 1;
            const FootPlacement& at = foot_at[s][size_t(f)];
            c.position = {at.x, 0, at.z};
            c.yaw = at.yaw;
            clip.contacts.push_back(c);
            f = g;
        }
    std::sort(clip.contacts.begin(), clip.contacts.end(), [](const Contact& a, const Contact& b) {
        return a.first != b.first ? a.first < b.first : int(a.foot) < int(b.foot);
    });
    return clip;
}

std::vector<ProceduralClip> make_builtin_clips(const ProceduralOptions& o) {
    // The thesis' leader moves (media/salsa/moves.xml), sizes and overrides resolved
    // (X = DirX * SizeX, Z = DirZ * SizeZ); foot 2 = the pause beat.
    struct Move { const char* name; std::vector<PlannedStep> steps; };
    const std::vector<Move> moves{
        {"mambo", {{0, 20, -20, 0}, {1, -20, 20, 0}, {0, 0, -20, 0}, {2}, {1, -20, 20, 0}, {0, 20, -20, 0}, {1, 0, 20, 0}, {2}}},
        {"rumba", {{0, -5, -35, 0}, {1, 5, 35, 0}, {0, 0, -20, 0}, {2}, {1, -5, 35, 0}, {0, 5, -35, 0}, {1, 0, 20, 0}, {2}}},
        {"cumbia", {{0, -35, -15, 90}, {1, 15, -35, -90}, {0, 0, -20, 0}, {2}, {1, -35, 20, -90}, {0, 20, 35, 90}, {1, 0, 20, 0}, {2}}},
        {"diagonal", {{0, 20, 20, -45}, {0, 0, -20, 0}, {1, 20, -20, 45}, {1, 0, 20, 0}, {0, 20, 20, -45}, {0, 0, -20, 0}, {1, 20, -20, 45}, {1, 0, 20, 0}}},
        {"pasito", {{0, 20, 10, 0}, {0, 20, -30, 0}, {0, 20, 10, 0}, {0, 0, -20, 0}, {1, 20, -10, 0}, {1, 20, 30, 0}, {1, 20, -10, 0}, {1, 0, 20, 0}}},
        {"turn_right", {{0, 20, -20, 0}, {1, -20, 20, -179}, {0, 0, 20, -179}, {2}, {1, -20, 20, 0}, {0, 20, -20, 0}, {1, 0, 20, 0}, {2}}},
    };
    // Two people: the same steps in two styles, named for the database's role filter; and each
    // move danced twice per role with other per-beat draws ("mambo_leader_2"), so that the
    // synthesis has more than one take of a step to choose from and bars do not repeat.
    struct Role { const char* suffix; bool follower; uint64_t seed; };
    const Role roles[2] = {{"_leader", false, 11}, {"_follower", true, 23}};
    constexpr int kTakes = 2;
    std::vector<ProceduralClip> clips;
    for (int take = 1; take <= kTakes; ++take)
        for (const Role& role : roles)
            for (size_t i = 0; i < moves.size(); ++i) {
                ProceduralOptions styled = o;
                styled.follower = role.follower;
                styled.style_seed = o.style_seed * 1000 + role.seed * 10 + i + 100 * uint64_t(take - 1);
                const std::string name = std::string(moves[i].name) + role.suffix + (take > 1 ? "_" + std::to_string(take) : "");
                clips.push_back(make_procedural_clip(name, moves[i].steps, styled));
            }
    return clips;
}

} // namespace duet::stepspace
