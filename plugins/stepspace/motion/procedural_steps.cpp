// The procedural step model (procedural_steps.h).
#include "procedural_steps.h"

#include "steps.h"

#include "duet/builtin_skeleton.h"
#include "duet/error.h"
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

double smoothstep(double u) {
    u = std::clamp(u, 0.0, 1.0);
    return u * u * (3 - 2 * u);
}

// Zero-phase exponential smoothing (forward then backward), for pelvis paths.
void smooth(std::vector<double>& v, double alpha) {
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

    // Per frame: foot placements, heights and the weight (0 = on the left foot, 1 = right).
    std::vector<FootPlacement> foot_at[2];
    std::vector<double> foot_lift[2], weight(size_t(frames), 0.5);
    std::vector<char> planted[2];
    for (int s = 0; s < 2; ++s) {
        foot_at[s].assign(size_t(frames), s == 0 ? feet[0].at : feet[1].at);
        foot_lift[s].assign(size_t(frames), 0.0);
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
                const double sh = smoothstep(u);
                foot_at[s][size_t(f)] = {ev.from.x + sh * (ev.to.x - ev.from.x), ev.from.z + sh * (ev.to.z - ev.from.z),
                                         wrap_angle(ev.from.yaw + sh * wrap_angle(ev.to.yaw - ev.from.yaw))};
                const double w = 2 * u - 1;
                foot_lift[s][size_t(f)] = o.lift * (1 - w * w * w * w);
                planted[s][size_t(f)] = 0;
            }
        }
    }
    // Weight: moves onto a foot as it lands, over the first half of the next beat.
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
        smooth(weight, 0.35);
    }

    // 2. The pelvis: over the weighted foot, facing between the feet, low enough to reach.
    const size_t nframes = size_t(frames);
    std::vector<double> px(nframes), pz(nframes), py(nframes), yaw(nframes);
    double prev_yaw = 0;
    for (int f = 0; f < frames; ++f) {
        const FootPlacement& l = foot_at[0][size_t(f)];
        const FootPlacement& r = foot_at[1][size_t(f)];
        const double w = 0.25 + 0.5 * weight[size_t(f)];  // never fully over one foot
        px[size_t(f)] = l.x + w * (r.x - l.x);
        pz[size_t(f)] = l.z + w * (r.z - l.z);
        const double yl = prev_yaw + wrap_angle(l.yaw - prev_yaw), yr = prev_yaw + wrap_angle(r.yaw - prev_yaw);
        yaw[size_t(f)] = prev_yaw = 0.5 * (yl + yr);
    }
    smooth(px, 0.3);
    smooth(pz, 0.3);
    smooth(yaw, 0.3);
    // Height: the standing height less a bob, lowered where a leg could not reach its foot.
    const double reach = 0.985 * (kThigh + kShin);
    for (int f = 0; f < frames; ++f) {
        double h = kAnkleHeight + kHipDrop + 0.97 * (kThigh + kShin) - 1.0 * std::abs(weight[size_t(f)] - 0.5);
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
        smooth(sm, 0.4);
        for (int f = 0; f < frames; ++f) py[size_t(f)] = std::min(sm[size_t(f)], py[size_t(f)]);
    }

    // 3. Joint rotations per frame.
    const int hips = sk.index("Hips"), lowerback = sk.index("LowerBack");
    const FootJoints legs[2] = {find_foot_joints(sk, Foot::Left), find_foot_joints(sk, Foot::Right)};
    const int arm[2] = {sk.index("LeftArm"), sk.index("RightArm")};
    const int forearm[2] = {sk.index("LeftForeArm"), sk.index("RightForeArm")};
    for (int f = 0; f < frames; ++f) {
        const double sway = (weight[size_t(f)] - 0.5) * 2;  // -1 on the left foot, +1 on the right
        // Salsa hip: the pelvis tilts and twists over the weighted leg; the spine takes it back.
        const double roll = -7 * kDeg * sway, twist = 8 * kDeg * sway;
        const glm::dquat hips_q = facing(yaw[size_t(f)]) * about(kUp, twist) * about({0, 0, 1}, roll);
        m.root_positions[size_t(f)] = {px[size_t(f)], py[size_t(f)], pz[size_t(f)]};
        m.rotation(f, hips) = hips_q;
        m.rotation(f, lowerback) = glm::inverse(about(kUp, twist) * about({0, 0, 1}, roll)) * about(kUp, -0.3 * twist);

        const glm::dvec3 root(px[size_t(f)], py[size_t(f)], pz[size_t(f)]);
        for (int s = 0; s < 2; ++s) {
            const FootJoints& leg = legs[s];
            const FootPlacement& at = foot_at[s][size_t(f)];
            const glm::dvec3 hip = root + hips_q * sk.joints[size_t(leg.hip)].offset;  // the HipJoint has no rotation
            const glm::dvec3 ankle(at.x, kAnkleHeight + foot_lift[s][size_t(f)], at.z);
            const glm::dvec3 front = direction_of_yaw(at.yaw);
            const TwoBoneResult ik = solve_two_bone(hip, kThigh, kShin, ankle, 0.5 * (hip + ankle) + 40.0 * front);
            const glm::dquat thigh_w = basis_rotation({0, -1, 0}, {0, 0, 1}, ik.middle - hip, front);
            const glm::dquat shin_w = basis_rotation({0, -1, 0}, {0, 0, 1}, ik.end - ik.middle, front);
            const glm::dquat foot_w = facing(at.yaw);
            m.rotation(f, leg.hip) = glm::inverse(hips_q) * thigh_w;
            m.rotation(f, leg.knee) = glm::inverse(thigh_w) * shin_w;
            m.rotation(f, leg.ankle) = glm::inverse(shin_w) * foot_w;
        }
        // Arms hang bent at the elbow and swing against the opposite foot.
        for (int s = 0; s < 2; ++s) {
            const double side = s == 0 ? 1 : -1;
            const FootPlacement other = relative_to({px[size_t(f)], pz[size_t(f)], yaw[size_t(f)]}, foot_at[1 - s][size_t(f)]);
            const double swing = std::clamp(other.x / 25.0, -1.0, 1.0) * 18 * kDeg;
            m.rotation(f, arm[s]) = about({1, 0, 0}, -swing) * about({0, 0, 1}, -side * 72 * kDeg);
            m.rotation(f, forearm[s]) = about(kUp, -side * 45 * kDeg);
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
    // The leader moves of ../shared/fixtures/seed/moves.xml, sizes and overrides resolved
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
    std::vector<ProceduralClip> clips;
    for (const Move& mv : moves) clips.push_back(make_procedural_clip(mv.name, mv.steps, o));
    return clips;
}

} // namespace duet::stepspace
