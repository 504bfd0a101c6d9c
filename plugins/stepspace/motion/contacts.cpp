// Footstep detection (contacts.h).
#include "contacts.h"

#include "duet/error.h"
#include "duet/joints.h"

#include <algorithm>
#include <cmath>

namespace duet::stepspace {

namespace {

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0;
    size_t k = size_t(std::clamp(p, 0.0, 1.0) * double(v.size() - 1));
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
    return v[k];
}

} // namespace

FootJoints find_foot_joints(const Skeleton& s, Foot foot) {
    const bool left = foot == Foot::Left;
    FootJoints f;
    f.hip = require_joint(s, left ? JointRole::LeftThigh : JointRole::RightThigh);
    f.knee = require_joint(s, left ? JointRole::LeftKnee : JointRole::RightKnee);
    f.ankle = require_joint(s, left ? JointRole::LeftAnkle : JointRole::RightAnkle);
    f.toe = find_joint(s, left ? JointRole::LeftToe : JointRole::RightToe);
    return f;
}

FootTrack foot_track(const Motion& m, const FootJoints& fj) {
    FootTrack t;
    const int n = m.frames();
    t.ankle.resize(size_t(n));
    t.toe.resize(size_t(n));
    t.height.resize(size_t(n));
    t.speed.resize(size_t(n));
    for (int f = 0; f < n; ++f) {
        WorldPose w = m.world_pose(f);
        t.ankle[size_t(f)] = w.positions[size_t(fj.ankle)];
        // Without a toe joint, the ankle's End Site (or the ankle itself) stands in for it.
        t.toe[size_t(f)] = fj.toe >= 0 ? w.positions[size_t(fj.toe)] : end_site_position(m.skeleton, w, fj.ankle);
        t.height[size_t(f)] = std::min(t.ankle[size_t(f)].y, t.toe[size_t(f)].y);
    }
    // Speed of the lower point, by central differences over about 1/60 s (CMU walks are 120 fps).
    const int k = std::max(1, int(std::lround(m.fps() / 60.0)));
    for (int f = 0; f < n; ++f) {
        int a = std::max(0, f - k), b = std::min(n - 1, f + k);
        if (b == a) { t.speed[size_t(f)] = 0; continue; }
        const auto& pts = t.toe[size_t(f)].y < t.ankle[size_t(f)].y ? t.toe : t.ankle;
        glm::dvec3 d = pts[size_t(b)] - pts[size_t(a)];
        t.speed[size_t(f)] = std::hypot(d.x, d.z) / ((b - a) * m.frame_time);
    }
    return t;
}

double two_mode_threshold(const std::vector<double>& values, double lo, double hi) {
    constexpr int bins = 128;
    std::vector<double> hist(bins, 0.0);
    double total = 0;
    for (double v : values) {
        if (!std::isfinite(v)) continue;
        int b = int((std::clamp(v, lo, hi) - lo) / (hi - lo) * (bins - 1) + 0.5);
        hist[size_t(b)] += 1;
        total += 1;
    }
    if (total == 0) return 0.5 * (lo + hi);
    double sum_all = 0;
    for (int b = 0; b < bins; ++b) sum_all += b * hist[size_t(b)];
    double w0 = 0, sum0 = 0, best = -1;
    int best_bin = bins / 2;
    for (int b = 0; b < bins - 1; ++b) {
        w0 += hist[size_t(b)];
        sum0 += b * hist[size_t(b)];
        double w1 = total - w0;
        if (w0 == 0 || w1 == 0) continue;
        double m0 = sum0 / w0, m1 = (sum_all - sum0) / w1;
        double between = w0 * w1 * (m0 - m1) * (m0 - m1);
        if (between > best) { best = between; best_bin = b; }
    }
    return lo + (best_bin + 0.5) * (hi - lo) / (bins - 1);
}

ContactResult detect_contacts(const Motion& m, const ContactOptions& o) {
    ContactResult result;
    const int n = m.frames();
    if (n == 0) return result;
    const int skip = m.tpose_first_frame ? 1 : 0;
    FootTrack tracks[2] = {foot_track(m, find_foot_joints(m.skeleton, Foot::Left)),
                           foot_track(m, find_foot_joints(m.skeleton, Foot::Right))};
    // One floor for both feet: a low percentile, robust to the few frames that dip below it.
    std::vector<double> all;
    for (auto& t : tracks) all.insert(all.end(), t.height.begin() + skip, t.height.end());
    const double floor = percentile(all, 0.02);
    const int min_frames = std::max(3, int(std::lround(o.min_duration * m.fps())));
    const int bridge = std::max(1, int(std::lround(o.bridge * m.fps())));

    for (int side = 0; side < 2; ++side) {
        const FootTrack& t = tracks[side];
        std::vector<double> rel(t.height.begin() + skip, t.height.end());
        for (double& h : rel) h -= floor;
        std::vector<double> logv;
        for (size_t f = size_t(skip); f < t.speed.size(); ++f) logv.push_back(std::log(t.speed[f] + 1.0));
        FootThresholds th;
        th.floor = floor;
        th.height = o.height_threshold > 0 ? o.height_threshold : std::clamp(two_mode_threshold(rel, 0, 30), 2.0, 10.0);
        th.speed = o.speed_threshold > 0 ? o.speed_threshold
                                         : std::clamp(std::exp(two_mode_threshold(logv, 0, std::log(500.0))) - 1, 8.0, 60.0);
        result.thresholds[side] = th;

        // Hysteresis state machine over frames.
        std::vector<char> planted(size_t(n), 0);
        bool on = false;
        const double h_in = th.height, v_in = th.speed, h_out = th.height * o.hysteresis, v_out = th.speed * o.hysteresis;
        for (int f = skip; f < n; ++f) {
            double h = t.height[size_t(f)] - floor, v = t.speed[size_t(f)];
            on = on ? (h < h_out && v < v_out) : (h < h_in && v < v_in);
            planted[size_t(f)] = on;
        }
        // Bridge short gaps in which the foot stays low.
        for (int f = skip; f < n;) {
            if (planted[size_t(f)]) { ++f; continue; }
            int g = f;
            while (g < n && !planted[size_t(g)]) ++g;
            bool low = true;
            for (int x = f; x < g; ++x) low &= t.height[size_t(x)] - floor < h_out;
            if (f > skip && g < n && g - f <= bridge && low)
                for (int x = f; x < g; ++x) planted[size_t(x)] = 1;
            f = g;
        }
        // Runs long enough become contacts.
        for (int f = skip; f < n;) {
            if (!planted[size_t(f)]) { ++f; continue; }
            int g = f;
            while (g < n && planted[size_t(g)]) ++g;
            if (g - f >= min_frames) {
                Contact c;
                c.foot = Foot(side);
                c.first = f;
                c.last = g - 1;
                // Where: the ankle over the middle half of the contact (the ends roll on and off).
                int a = f + (g - f) / 4, b = std::max(a + 1, g - (g - f) / 4);
                glm::dvec3 sum(0.0);
                double sx = 0, sz = 0;
                for (int x = a; x < b; ++x) {
                    sum += t.ankle[size_t(x)];
                    double y = yaw_of(t.toe[size_t(x)] - t.ankle[size_t(x)]);
                    sx += std::cos(y);
                    sz += std::sin(y);
                }
                c.position = sum / double(b - a);
                c.position.y = floor;
                c.yaw = std::atan2(sz, sx);
                result.contacts.push_back(c);
            }
            f = g;
        }
    }
    std::sort(result.contacts.begin(), result.contacts.end(), [](const Contact& a, const Contact& b) {
        return a.first != b.first ? a.first < b.first : int(a.foot) < int(b.foot);
    });
    return result;
}

} // namespace duet::stepspace
