// Evaluation of synthesized and captured dancing (evaluate.h).
#include "evaluate.h"

#include "contacts.h"
#include "leg_plant.h"
#include "steps.h"

#include "duet/joints.h"

#include <algorithm>
#include <vector>

namespace duet::stepspace {

namespace {

constexpr double kDeg = M_PI / 180.0;

// Running mean and maximum of a figure.
struct Stat {
    double sum = 0, max = 0;
    int n = 0;
    void add(double v) { sum += v, max = std::max(max, v), ++n; }
    double mean() const { return n ? sum / n : kNotMeasured; }
    double maximum() const { return n ? max : kNotMeasured; }
};

struct FootFrames {
    std::vector<glm::dvec2> ankle;  // on the floor
    std::vector<glm::dvec3> ankle3, toe3;
    std::vector<double> yaw;
};

// Horizontal path length of the foot's contact point over frames [a, b]: from each frame to the
// next, how far the lower of ankle and toe (in the earlier frame) moves on the floor. A foot that
// rolls up onto its ball before lifting off (its ankle rising and moving back a few cm about a
// still toe) does not slide; the ankle's path counted that roll as slide, which made the plant
// flatten every heel rise. A flat foot skating moves both points, and counts.
// A pivot stance (`on_ball`) is measured at the ball (the toe) throughout: the foot turns about it.
double contact_path_length(const FootFrames& foot, int a, int b, bool on_ball = false) {
    double len = 0;
    for (int f = std::max(a, 0); f < b && f + 1 < int(foot.ankle3.size()); ++f) {
        const std::vector<glm::dvec3>& p = on_ball || foot.toe3[size_t(f)].y < foot.ankle3[size_t(f)].y ? foot.toe3 : foot.ankle3;
        const glm::dvec3 d = p[size_t(f + 1)] - p[size_t(f)];
        len += std::hypot(d.x, d.z);
    }
    return len;
}

// The first frame at or after time t, and the last at or before it (clamped to the motion).
int frame_after(double t, double dt, int frames) { return std::clamp(int(std::ceil(t / dt - 1e-9)), 0, frames - 1); }
int frame_before(double t, double dt, int frames) { return std::clamp(int(std::floor(t / dt + 1e-9)), 0, frames - 1); }

// A detected contact starts when the foot is low and its lower point slow (a central
// difference): that can be a frame before the foot has come to rest (a foot coming straight
// down barely moves horizontally) or a frame after (the difference still sees the last moving
// frame). The touch-down is the contact's first frame in which the foot is at rest: ankle
// and toe within `kRest` cm (half a millimetre) of where they stand two frames into the
// contact (the toe too, for a foot pivoting about its ankle). A pivot (`on_ball`) is at rest
// when its ball is: its ankle swings round the ball all through the stance.
constexpr double kRest = 0.05;
int contact_onset(const std::vector<glm::dvec3>& ankle_path, const std::vector<glm::dvec3>& toe, const Contact& c, bool on_ball = false) {
    const std::vector<glm::dvec3>& ankle = on_ball ? toe : ankle_path;
    // A foot that comes down gently is low and slow (in contact for the detector) a few frames
    // before it stops: the reference is the first frame from two into the contact on at which
    // it stands still for a frame.
    int ref = std::min(c.first + 2, c.last);
    auto moving = [&](int f) {
        return glm::length(ankle[size_t(f + 1)] - ankle[size_t(f)]) > kRest || glm::length(toe[size_t(f + 1)] - toe[size_t(f)]) > kRest;
    };
    while (ref < c.last && moving(ref)) ++ref;
    const size_t r = size_t(ref);
    auto still = [&](int f) {
        return glm::length(ankle[size_t(f)] - ankle[r]) <= kRest && glm::length(toe[size_t(f)] - toe[r]) <= kRest;
    };
    int f = c.first;
    while (f < c.last && !still(f)) ++f;
    while (f > 0 && still(f - 1)) --f;
    return f;
}

} // namespace

double segment_distance(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& q0, const glm::dvec3& q1) {
    // Closest points of two segments: minimise |p0 + s d1 - (q0 + t d2)| over s, t in [0, 1].
    const glm::dvec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const double a = glm::dot(d1, d1), e = glm::dot(d2, d2), f = glm::dot(d2, r);
    double s = 0, t = 0;
    if (a <= 1e-12 && e <= 1e-12) return glm::length(r);
    if (a <= 1e-12) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = glm::dot(d1, r);
        if (e <= 1e-12) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = glm::dot(d1, d2), denom = a * e - b * b;
            s = denom > 1e-12 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0) t = 0, s = std::clamp(-c / a, 0.0, 1.0);
            else if (t > 1) t = 1, s = std::clamp((b - c) / a, 0.0, 1.0);
        }
    }
    return glm::length(p0 + s * d1 - (q0 + t * d2));
}

DancerEvaluation evaluate_dancer(const Motion& m, const DancerFootplan* plan, const Song* song) {
    DancerEvaluation ev;
    ev.frame_time = m.frame_time;
    const int n = m.frames();
    if (n == 0) return ev;
    const double dt = m.frame_time;
    const Skeleton& sk = m.skeleton;
    const FootJoints legs[2] = {find_foot_joints(sk, Foot::Left), find_foot_joints(sk, Foot::Right)};
    FootFrames feet[2];
    std::vector<glm::dvec2> root(static_cast<size_t>(n));
    double first_heading = 0, last_heading = 0;
    for (int f = 0; f < n; ++f) {
        const WorldPose w = m.world_pose(f);
        for (int s = 0; s < 2; ++s) {
            const glm::dvec3 a = w.positions[size_t(legs[s].ankle)], t = w.positions[size_t(legs[s].toe)];
            feet[s].ankle.push_back({a.x, a.z});
            feet[s].ankle3.push_back(a);
            feet[s].toe3.push_back(t);
            feet[s].yaw.push_back(yaw_of(t - a));
        }
        root[size_t(f)] = {w.positions[0].x, w.positions[0].z};
        if (f == 0) first_heading = pelvis_yaw(sk, w);
        if (f == n - 1) last_heading = pelvis_yaw(sk, w);
    }
    for (int f = 0; f < n; ++f) ev.root_wander_cm = std::max(ev.root_wander_cm, glm::length(root[size_t(f)] - root[0]));
    ev.root_drift_cm = glm::length(root.back() - root.front());
    ev.heading_drift_deg = std::abs(wrap_angle(last_heading - first_heading)) / kDeg;

    const std::vector<Contact> contacts = detect_contacts(m).contacts;
    Stat slide;
    if (plan) {
        Stat place, heading, timing;
        const std::vector<bool> pivot = pivot_steps(*plan);
        for (size_t i = 0; i < plan->steps.size(); ++i) {
            const Footstep& s = plan->steps[i];
            const FootFrames& ff = feet[int(s.foot)];
            const int f = frame_after(s.touch_down, dt, n);
            if (pivot[i]) {
                // A pivot lands short of f1's heading and turns on its ball (leg_plant.h):
                // the ball at touch-down against the pivot's footprint, the heading at the
                // stance's end (the last frame before the foot's next lift-off) against f1's.
                const double reach = ball_reach(sk.joints[size_t(legs[int(s.foot)].toe)].offset);
                const glm::dvec3& toe = ff.toe3[size_t(f)];
                place.add(glm::length(glm::dvec2(toe.x, toe.z) - pivot_ball(s.f1, pivot_floor_turn(s), reach)));
                int end = n - 1;
                for (size_t k = i + 1; k < plan->steps.size(); ++k)
                    if (plan->steps[k].foot == s.foot) { end = frame_before(plan->steps[k].lift_off, dt, n); break; }
                heading.add(std::abs(wrap_angle(ff.yaw[size_t(end)] - s.f1.yaw)) / kDeg);
            } else {
                place.add(glm::length(ff.ankle[size_t(f)] - glm::dvec2(s.f1.x, s.f1.z)));
                heading.add(std::abs(wrap_angle(ff.yaw[size_t(f)] - s.f1.yaw)) / kDeg);
            }
            double best = 1e300, signed_best = kNotMeasured;
            for (const Contact& c : contacts) {
                const double d = c.foot == s.foot ? contact_onset(ff.ankle3, ff.toe3, c, pivot[i]) * dt - s.touch_down : 1e300;
                if (std::abs(d) < best) best = std::abs(d), signed_best = d;
            }
            ev.timing_ms.push_back(best <= 0.25 ? signed_best * 1000 : kNotMeasured);
            if (best <= 0.25) {
                timing.add(best * 1000);
                ++ev.touchdowns_found;
                if (best <= dt + 1e-9) ++ev.touchdowns_within_frame;
            }
        }
        ev.steps = place.n;
        ev.placement_mean_cm = place.mean(), ev.placement_max_cm = place.maximum();
        ev.heading_error_mean_deg = heading.mean(), ev.heading_error_max_deg = heading.maximum();
        ev.timing_mean_ms = timing.mean(), ev.timing_max_ms = timing.maximum();
        // Planned stances of each foot: from time 0 or a touch-down to the next lift-off.
        for (int s = 0; s < 2; ++s) {
            double from = 0;
            bool on_ball = false;
            for (size_t i = 0; i < plan->steps.size(); ++i) {
                const Footstep& st = plan->steps[i];
                if (int(st.foot) != s) continue;
                slide.add(contact_path_length(feet[s], frame_after(from, dt, n), frame_before(st.lift_off, dt, n), on_ball));
                from = st.touch_down;
                on_ball = pivot[i];
            }
            slide.add(contact_path_length(feet[s], frame_after(from, dt, n), n - 1, on_ball));
        }
    } else {
        Stat beat;
        std::vector<double> offsets;
        for (const Contact& c : contacts) {
            slide.add(contact_path_length(feet[int(c.foot)], c.first, c.last));
            if (song && !song->beats.empty()) {
                const double t = c.first * dt;  // captured feet never rest to half a millimetre
                auto it = std::lower_bound(song->beats.begin(), song->beats.end(), t, [](const Beat& b, double x) { return b.time < x; });
                double d = 1e300;
                if (it != song->beats.end()) d = std::min(d, std::abs(it->time - t));
                if (it != song->beats.begin()) d = std::min(d, std::abs(std::prev(it)->time - t));
                beat.add(d * 1000);
                offsets.push_back(d * 1000);
            }
        }
        ev.contact_to_beat_mean_ms = beat.mean();
        if (!offsets.empty()) {
            std::sort(offsets.begin(), offsets.end());
            ev.contact_to_beat_median_ms = offsets[offsets.size() / 2];
        }
    }
    ev.stances = slide.n;
    ev.slide_mean_cm = slide.mean(), ev.slide_max_cm = slide.maximum();
    return ev;
}

CoupleEvaluation evaluate_couple(const Motion& a, const Motion& b) {
    CoupleEvaluation ev;
    const int n = std::min(a.frames(), b.frame_time > 0 ? int(std::floor(b.duration() / a.frame_time + 1e-9)) + 1 : 0);
    if (n <= 0 || a.frame_time <= 0) return ev;
    ev.frames = n;
    struct Body {
        int hips, neck;
        FootJoints legs[2];
    };
    auto body = [](const Skeleton& sk) {
        Body r;
        r.hips = std::max(0, find_joint(sk, JointRole::Hips));  // else the root
        r.neck = -1;  // the top of the trunk segment
        for (JointRole top : {JointRole::Neck, JointRole::Chest, JointRole::Head})
            if (r.neck < 0) r.neck = find_joint(sk, top);
        r.legs[0] = find_foot_joints(sk, Foot::Left), r.legs[1] = find_foot_joints(sk, Foot::Right);
        return r;
    };
    const Body ba = body(a.skeleton), bb = body(b.skeleton);
    std::vector<double> hips;
    hips.reserve(size_t(n));
    double trunk = 1e300, legs = 1e300;
    int facing = 0;
    for (int f = 0; f < n; ++f) {
        const double t = f * a.frame_time;
        const WorldPose wa = a.world_pose(f), wb = b.world_pose(t);
        const glm::dvec3 ha = wa.positions[size_t(ba.hips)], hb = wb.positions[size_t(bb.hips)];
        if (ba.neck >= 0 && bb.neck >= 0)
            trunk = std::min(trunk, segment_distance(ha, wa.positions[size_t(ba.neck)], hb, wb.positions[size_t(bb.neck)]));
        for (int s = 0; s < 2; ++s)
            for (int u = 0; u < 2; ++u) {
                const FootJoints& la = ba.legs[s];
                const FootJoints& lb = bb.legs[u];
                const glm::dvec3 A[3] = {wa.positions[size_t(la.hip)], wa.positions[size_t(la.knee)], wa.positions[size_t(la.ankle)]};
                const glm::dvec3 B[3] = {wb.positions[size_t(lb.hip)], wb.positions[size_t(lb.knee)], wb.positions[size_t(lb.ankle)]};
                for (int i = 0; i < 2; ++i)
                    for (int k = 0; k < 2; ++k) legs = std::min(legs, segment_distance(A[i], A[i + 1], B[k], B[k + 1]));
            }
        const glm::dvec2 d(hb.x - ha.x, hb.z - ha.z);
        hips.push_back(glm::length(d));
        const double to_b = yaw_of({d.x, 0, d.y}), to_a = yaw_of({-d.x, 0, -d.y});
        if (std::abs(wrap_angle(pelvis_yaw(a.skeleton, wa) - to_b)) <= 60 * kDeg &&
            std::abs(wrap_angle(pelvis_yaw(b.skeleton, wb) - to_a)) <= 60 * kDeg)
            ++facing;
    }
    if (ba.neck >= 0 && bb.neck >= 0) ev.trunk_min_cm = trunk;
    ev.legs_min_cm = legs;
    std::vector<double> sorted = hips;
    std::sort(sorted.begin(), sorted.end());
    auto pct = [&](double p) { return sorted[size_t(std::clamp(std::lround(p * (double(sorted.size()) - 1)), 0L, long(sorted.size()) - 1))]; };
    ev.hip_median_cm = pct(0.5), ev.hip_p5_cm = pct(0.05), ev.hip_min_cm = sorted.front(), ev.hip_max_cm = sorted.back();
    ev.facing_fraction = double(facing) / n;
    return ev;
}

void add_plant_report(DancerEvaluation& e, int plants, double mean_cm, double max_cm) {
    e.plants = plants;
    e.ik_correction_mean_cm = plants > 0 ? mean_cm : kNotMeasured;
    e.ik_correction_max_cm = plants > 0 ? max_cm : kNotMeasured;
}

DancerEvaluation combine(const DancerEvaluation& a, const DancerEvaluation& b) {
    auto mean = [](double x, int nx, double y, int ny) {
        if (nx == 0 && ny == 0) return kNotMeasured;
        if (nx == 0) return y;
        if (ny == 0) return x;
        return (x * nx + y * ny) / (nx + ny);
    };
    auto max = [](double x, double y) { return std::isnan(x) ? y : std::isnan(y) ? x : std::max(x, y); };
    DancerEvaluation c;
    c.steps = a.steps + b.steps;
    c.placement_mean_cm = mean(a.placement_mean_cm, a.steps, b.placement_mean_cm, b.steps);
    c.placement_max_cm = max(a.placement_max_cm, b.placement_max_cm);
    c.heading_error_mean_deg = mean(a.heading_error_mean_deg, a.steps, b.heading_error_mean_deg, b.steps);
    c.heading_error_max_deg = max(a.heading_error_max_deg, b.heading_error_max_deg);
    c.touchdowns_found = a.touchdowns_found + b.touchdowns_found;
    c.touchdowns_within_frame = a.touchdowns_within_frame + b.touchdowns_within_frame;
    c.timing_mean_ms = mean(a.timing_mean_ms, a.touchdowns_found, b.timing_mean_ms, b.touchdowns_found);
    c.timing_max_ms = max(a.timing_max_ms, b.timing_max_ms);
    c.stances = a.stances + b.stances;
    c.slide_mean_cm = mean(a.slide_mean_cm, a.stances, b.slide_mean_cm, b.stances);
    c.slide_max_cm = max(a.slide_max_cm, b.slide_max_cm);
    c.contact_to_beat_mean_ms = mean(a.contact_to_beat_mean_ms, std::isnan(a.contact_to_beat_mean_ms) ? 0 : 1,
                                     b.contact_to_beat_mean_ms, std::isnan(b.contact_to_beat_mean_ms) ? 0 : 1);
    c.root_drift_cm = std::max(a.root_drift_cm, b.root_drift_cm);
    c.root_wander_cm = std::max(a.root_wander_cm, b.root_wander_cm);
    c.heading_drift_deg = std::max(a.heading_drift_deg, b.heading_drift_deg);
    c.plants = a.plants + b.plants;
    c.ik_correction_mean_cm = mean(a.ik_correction_mean_cm, a.plants, b.ik_correction_mean_cm, b.plants);
    c.ik_correction_max_cm = max(a.ik_correction_max_cm, b.ik_correction_max_cm);
    c.frame_time = a.frame_time;
    return c;
}

} // namespace duet::stepspace
