// naturalness.cpp: the naturalness figures of naturalness.h.
#include "naturalness.h"

#include "duet/error.h"
#include "duet/joints.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace duet::stepspace {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = 180.0 / kPi;

// --- joints by role ---------------------------------------------------------------------

// Each measure role as a joint role of the model's one alias table (duet/joints.h).
JointRole joint_role(Role r) {
    static const JointRole map[kRoleCount] = {
        JointRole::Hips,         JointRole::LeftThigh,  JointRole::LeftKnee,     JointRole::LeftAnkle,  JointRole::LeftToe,
        JointRole::RightThigh,   JointRole::RightKnee,  JointRole::RightAnkle,   JointRole::RightToe,   JointRole::Spine,
        JointRole::Chest,        JointRole::Neck,       JointRole::UpperNeck,    JointRole::Head,       JointRole::LeftShoulder,
        JointRole::LeftElbow,    JointRole::LeftWrist,  JointRole::RightShoulder, JointRole::RightElbow, JointRole::RightWrist};
    return map[int(r)];
}

int find_role(const Skeleton& sk, Role r, const std::string& source) {
    try {
        return require_joint(sk, joint_role(r), source.empty() ? "motion" : source);
    } catch (const Error& e) {
        throw Error(std::string("naturalness: ") + e.what());
    }
}

// --- small statistics -----------------------------------------------------------------------

double median(std::vector<double> v) { return percentile(std::move(v), 50); }

double mean_of(const std::vector<double>& v) {
    return v.empty() ? kNaN : std::accumulate(v.begin(), v.end(), 0.0) / double(v.size());
}

// Population mean and std.
void mean_std(const std::vector<double>& v, double& mean, double& std) {
    mean = mean_of(v);
    double s = 0;
    for (double x : v) s += (x - mean) * (x - mean);
    std = v.empty() ? kNaN : std::sqrt(s / double(v.size()));
}

double pearson(const std::vector<double>& a, const std::vector<double>& b) {
    double ma, sa, mb, sb;
    mean_std(a, ma, sa);
    mean_std(b, mb, sb);
    if (!(sa > 1e-12 && sb > 1e-12)) return 0;  // a still signal correlates with nothing
    double c = 0;
    for (size_t i = 0; i < a.size(); ++i) c += (a[i] - ma) * (b[i] - mb);
    return c / double(a.size()) / (sa * sb);
}

void append(std::vector<double>& to, const std::vector<double>& from) { to.insert(to.end(), from.begin(), from.end()); }

void unwrap(std::vector<double>& radians) {
    for (size_t i = 1; i < radians.size(); ++i) radians[i] = radians[i - 1] + wrap_angle(radians[i] - radians[i - 1]);
}

// --- frames, windows and poses ----------------------------------------------------------

int round_frames(double seconds, double frame_time) { return int(std::lround(seconds / frame_time)); }

// Start frames of the complete 2 s windows, hop 0.5 s.
std::vector<int> window_starts(int frames, double frame_time) {
    const int w = round_frames(2.0, frame_time), hop = std::max(1, round_frames(0.5, frame_time));
    std::vector<int> s;
    for (int f = 0; f + w <= frames; f += hop) s.push_back(f);
    return s;
}
int window_length(double frame_time) { return round_frames(2.0, frame_time); }

struct Facing {
    glm::dvec3 left{1, 0, 0}, forward{0, 0, 1};
    glm::dvec3 coords(const glm::dvec3& v) const { return {glm::dot(v, left), v.y, glm::dot(v, forward)}; }
};

// forward = up x (left hip -> right hip), horizontal; left = up x forward.
Facing facing(const DancerTrack& t, int f) {
    const glm::dvec3 a = t.at(f, Role::RightHip) - t.at(f, Role::LeftHip);
    glm::dvec3 fw(a.z, 0, -a.x);
    Facing r;
    const double len = glm::length(fw);
    if (len < 1e-9) return r;  // hips on top of each other: keep the default frame
    r.forward = fw / len;
    r.left = {r.forward.z, 0, -r.forward.x};
    return r;
}

// Thigh + shin, median over frames, mean of both legs.
double leg_length(const DancerTrack& t) {
    std::vector<double> l;
    l.reserve(size_t(t.frames()) * 2);
    for (int f = 0; f < t.frames(); ++f) {
        l.push_back(glm::distance(t.at(f, Role::LeftHip), t.at(f, Role::LeftKnee)) + glm::distance(t.at(f, Role::LeftKnee), t.at(f, Role::LeftAnkle)));
        l.push_back(glm::distance(t.at(f, Role::RightHip), t.at(f, Role::RightKnee)) +
                    glm::distance(t.at(f, Role::RightKnee), t.at(f, Role::RightAnkle)));
    }
    return median(l);
}

// The 12 body-pose joints; the mirror swaps pairs (2k, 2k+1) from index 2 on.
constexpr Role kPoseJoints[12] = {Role::Chest,     Role::Head,       Role::LeftShoulder, Role::RightShoulder, Role::LeftElbow, Role::RightElbow,
                                  Role::LeftWrist, Role::RightWrist, Role::LeftKnee,     Role::RightKnee,     Role::LeftAnkle, Role::RightAnkle};
using BodyPose = std::array<glm::dvec3, 12>;

// Body poses: joints minus the hips in the facing frame, in cm of an 83 cm leg.
std::vector<BodyPose> body_poses(const DancerTrack& t) {
    const double leg = leg_length(t);
    const double scale = leg > 1e-6 ? 83.0 / leg : 1.0;
    std::vector<BodyPose> poses(static_cast<size_t>(t.frames()));
    for (int f = 0; f < t.frames(); ++f) {
        const Facing fr = facing(t, f);
        const glm::dvec3 hips = t.at(f, Role::Hips);
        for (int j = 0; j < 12; ++j) poses[size_t(f)][size_t(j)] = fr.coords(t.at(f, kPoseJoints[j]) - hips) * scale;
    }
    return poses;
}

// Central-difference velocity of a point track (one-sided at the ends), per second.
glm::dvec3 velocity(const std::vector<glm::dvec3>& x, int f, double dt) {
    const int n = int(x.size());
    const int a = std::max(0, f - 1), b = std::min(n - 1, f + 1);
    return b > a ? (x[size_t(b)] - x[size_t(a)]) / (double(b - a) * dt) : glm::dvec3(0.0);
}

std::vector<glm::dvec3> track_of(const DancerTrack& t, Role r) {
    std::vector<glm::dvec3> x(static_cast<size_t>(t.frames()));
    for (int f = 0; f < t.frames(); ++f) x[size_t(f)] = t.at(f, r);
    return x;
}

// --- contacts ------------------------------------------------------------------------------

struct FootPoints {
    std::vector<glm::dvec3> point[3];  // ankle, toe joint, toe end
    std::vector<double> low;           // the lowest of the three, world height
    std::vector<int> lowest;           // which one
};

FootPoints foot_points(const DancerTrack& t, int side) {
    FootPoints p;
    p.point[0] = track_of(t, side == 0 ? Role::LeftAnkle : Role::RightAnkle);
    p.point[1] = track_of(t, side == 0 ? Role::LeftToe : Role::RightToe);
    p.point[2].resize(static_cast<size_t>(t.frames()));
    for (int f = 0; f < t.frames(); ++f) p.point[2][size_t(f)] = t.toe_ends[size_t(f)][size_t(side)];
    p.low.resize(static_cast<size_t>(t.frames()));
    p.lowest.resize(static_cast<size_t>(t.frames()));
    for (size_t f = 0; f < p.low.size(); ++f) {
        int k = 0;
        for (int i = 1; i < 3; ++i)
            if (p.point[i][f].y < p.point[k][f].y) k = i;
        p.lowest[f] = k;
        p.low[f] = p.point[k][f].y;
    }
    return p;
}

struct FootContact {
    int first = 0, last = 0;
};

// Contacts of one foot (the rule in naturalness.h's header comment).
std::vector<FootContact> foot_contacts(const FootPoints& p, double floor, double dt) {
    const int n = int(p.low.size());
    std::vector<char> low(static_cast<size_t>(n)), planted(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) {
        const glm::dvec3 v = velocity(p.point[p.lowest[size_t(f)]], f, dt);
        low[size_t(f)] = p.low[size_t(f)] - floor < 5.0;
        planted[size_t(f)] = low[size_t(f)] && std::hypot(v.x, v.z) < 15.0;
    }
    // Bridge gaps of up to 2 frames between planted frames while the foot stays low.
    for (int f = 0; f < n;) {
        if (planted[size_t(f)]) { ++f; continue; }
        int g = f;
        while (g < n && !planted[size_t(g)]) ++g;
        bool stays_low = true;
        for (int k = f; k < g; ++k) stays_low = stays_low && low[size_t(k)];
        if (f > 0 && g < n && g - f <= 2 && stays_low)
            for (int k = f; k < g; ++k) planted[size_t(k)] = 1;
        f = g;
    }
    std::vector<FootContact> c;
    for (int f = 0; f < n;) {
        if (!planted[size_t(f)]) { ++f; continue; }
        int g = f;
        while (g < n && planted[size_t(g)]) ++g;
        if (g - f >= 3) c.push_back({f, g - 1});
        f = g;
    }
    return c;
}

// --- features per window ------------------------------------------------------------------

// amp() of every window of a per-frame signal.
std::vector<double> window_amplitudes(const std::vector<double>& x, double dt) {
    std::vector<double> amps;
    const int w = window_length(dt);
    for (int s : window_starts(int(x.size()), dt)) amps.push_back(oscillation_amplitude(std::vector<double>(x.begin() + s, x.begin() + s + w)));
    return amps;
}

// --- the sample's raw measurements, per dancer, pooled later ---------------------------------

struct DancerSamples {
    std::vector<double> landing_v, landing_h, hips_step, foot_pitch, tilt_fwd, tilt_side, wrist_speed, snippet_rms, hips_accel;
    long long elbow_frames = 0, elbow_locked = 0;
    long long accel_frames = 0, accel_spikes = 0;
    FeatureRows kinetic, geometric;
    int frames = 0;
};

void measure_contacts(const DancerTrack& t, DancerSamples& s) {
    const double dt = t.frame_time;
    FootPoints feet[2] = {foot_points(t, 0), foot_points(t, 1)};
    std::vector<double> lows = feet[0].low;
    append(lows, feet[1].low);
    const double floor = percentile(lows, 2);
    std::vector<int> touchdowns;
    for (int side = 0; side < 2; ++side) {
        const FootPoints& p = feet[side];
        for (const FootContact& c : foot_contacts(p, floor, dt)) {
            if (c.first == 0) continue;  // a motion starting planted has no touch-down there
            touchdowns.push_back(c.first);
            if (c.first < 3) continue;
            const std::vector<glm::dvec3>& x = p.point[p.lowest[size_t(c.first)]];
            double v = 0, h = 0;
            for (int f = c.first - 3; f < c.first; ++f) {
                const glm::dvec3 vel = velocity(x, f, dt);
                v += std::abs(vel.y) / 3;
                h += std::hypot(vel.x, vel.z) / 3;
            }
            s.landing_v.push_back(v);
            s.landing_h.push_back(h);
        }
    }
    std::sort(touchdowns.begin(), touchdowns.end());
    for (size_t i = 1; i < touchdowns.size(); ++i) {
        const int a = touchdowns[i - 1], b = touchdowns[i];
        const double gap = (b - a) * dt;
        if (gap < 0.2 - 1e-9 || gap > 1.0 + 1e-9) continue;
        double lo = 1e300, hi = -1e300;
        for (int f = a; f <= b; ++f) {
            lo = std::min(lo, t.at(f, Role::Hips).y);
            hi = std::max(hi, t.at(f, Role::Hips).y);
        }
        s.hips_step.push_back(hi - lo);
    }
}

void measure_angles(const DancerTrack& t, DancerSamples& s) {
    const int n = t.frames();
    const double dt = t.frame_time;
    for (int side = 0; side < 2; ++side) {
        const Role ankle = side == 0 ? Role::LeftAnkle : Role::RightAnkle, toe = side == 0 ? Role::LeftToe : Role::RightToe;
        std::vector<double> pitch(static_cast<size_t>(n));
        for (int f = 0; f < n; ++f) {
            const glm::dvec3 d = t.at(f, toe) - t.at(f, ankle);
            pitch[size_t(f)] = std::atan2(d.y, std::hypot(d.x, d.z)) * kDeg;
        }
        append(s.foot_pitch, window_amplitudes(pitch, dt));
    }
    std::vector<double> fwd(static_cast<size_t>(n)), side(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) {
        const glm::dvec3 v = facing(t, f).coords(t.at(f, Role::Chest) - t.at(f, Role::Hips));
        fwd[size_t(f)] = std::atan2(v.z, v.y);
        side[size_t(f)] = std::atan2(v.x, v.y);
    }
    unwrap(fwd);
    unwrap(side);
    for (auto* a : {&fwd, &side})
        for (double& x : *a) x *= kDeg;
    append(s.tilt_fwd, window_amplitudes(fwd, dt));
    append(s.tilt_side, window_amplitudes(side, dt));

    const Role arms[2][3] = {{Role::LeftShoulder, Role::LeftElbow, Role::LeftWrist}, {Role::RightShoulder, Role::RightElbow, Role::RightWrist}};
    for (const auto& arm : arms) {
        std::vector<glm::dvec3> rel(static_cast<size_t>(n));
        for (int f = 0; f < n; ++f) {
            const glm::dvec3 e = t.at(f, arm[1]);
            const glm::dvec3 u = t.at(f, arm[0]) - e, w = t.at(f, arm[2]) - e;
            const double lu = glm::length(u), lw = glm::length(w);
            if (lu > 1e-9 && lw > 1e-9) {
                const double angle = std::acos(std::clamp(glm::dot(u, w) / (lu * lw), -1.0, 1.0)) * kDeg;
                ++s.elbow_frames;
                s.elbow_locked += angle > 170.0;
            }
            rel[size_t(f)] = t.at(f, arm[2]) - t.at(f, Role::Chest);
        }
        for (int f = 0; f < n; ++f) s.wrist_speed.push_back(glm::length(velocity(rel, f, dt)));
    }
}

// Self-repeat: per 0.4 s snippet (5 poses 0.1 s apart, every 3rd frame) the RMS distance to the
// most similar snippet >= 1 s away within the same ~30 s segment.
void measure_snippets(const std::vector<BodyPose>& poses, double dt, DancerSamples& s) {
    const int n = int(poses.size());
    int offsets[5];
    for (int k = 0; k < 5; ++k) offsets[k] = round_frames(0.1 * k, dt);
    const int span = offsets[4], separation = round_frames(1.0, dt);
    const int segments = std::max(1, int(std::lround((n - 1) * dt / 30.0)));
    for (int g = 0; g < segments; ++g) {
        const int begin = int(int64_t(n) * g / segments), end = int(int64_t(n) * (g + 1) / segments);
        std::vector<int> starts;
        for (int f = begin; f + span < end; f += 3) starts.push_back(f);
        // Snippets flattened: 5 poses x 12 joints x 3 coordinates.
        const size_t width = 5 * 12 * 3;
        std::vector<double> flat(starts.size() * width);
        for (size_t i = 0; i < starts.size(); ++i)
            for (int k = 0; k < 5; ++k)
                for (int j = 0; j < 12; ++j)
                    for (int c = 0; c < 3; ++c) flat[i * width + size_t((k * 12 + j) * 3 + c)] = poses[size_t(starts[i] + offsets[k])][size_t(j)][c];
        std::vector<double> best(starts.size(), 1e300);  // squared-distance sums
        for (size_t i = 0; i < starts.size(); ++i) {
            const double* a = &flat[i * width];
            for (size_t j = i + 1; j < starts.size(); ++j) {
                if (starts[j] - starts[i] < separation) continue;
                const double bound = std::max(best[i], best[j]);
                const double* b = &flat[j * width];
                double sum = 0;
                for (size_t c = 0; c < width && sum < bound; c += 12) {
                    for (size_t q = c; q < c + 12; ++q) sum += (a[q] - b[q]) * (a[q] - b[q]);
                }
                if (sum < best[i]) best[i] = sum;
                if (sum < best[j]) best[j] = sum;
            }
        }
        for (double b : best)
            if (b < 1e299) s.snippet_rms.push_back(std::sqrt(b / 60.0));
    }
}

// Low-passed |x[t+1] - 2x[t] + x[t-1]| / dt^2 of one joint, frames 1..n-2.
std::vector<double> low_passed_acceleration(const DancerTrack& t, Role r) {
    const int n = t.frames();
    const double sigma = 0.025 / t.frame_time;  // 1.5 frames at 60 fps
    std::vector<double> c[3];
    for (int k = 0; k < 3; ++k) {
        c[k].resize(static_cast<size_t>(n));
        for (int f = 0; f < n; ++f) c[k][size_t(f)] = t.at(f, r)[k];
        c[k] = gaussian_low_pass(c[k], sigma);
    }
    std::vector<double> a;
    for (int f = 1; f + 1 < n; ++f) {
        glm::dvec3 d;
        for (int k = 0; k < 3; ++k) d[k] = c[k][size_t(f + 1)] - 2 * c[k][size_t(f)] + c[k][size_t(f - 1)];
        a.push_back(glm::length(d) / (t.frame_time * t.frame_time));
    }
    return a;
}

// Per joint: every reference dancer's low-passed acceleration pooled, p99.
std::array<double, kRoleCount> reference_accel_p99(const std::vector<const DancerTrack*>& dancers) {
    std::array<double, kRoleCount> p99{};
    for (int r = 0; r < kRoleCount; ++r) {
        std::vector<double> all;
        for (const DancerTrack* d : dancers) append(all, low_passed_acceleration(*d, Role(r)));
        p99[size_t(r)] = percentile(std::move(all), 99);
    }
    return p99;
}

void measure_acceleration(const DancerTrack& t, const std::array<double, kRoleCount>& ref_p99, DancerSamples& s) {
    const int n = t.frames();
    std::vector<char> spike(size_t(std::max(0, n - 2)), 0);
    for (int r = 0; r < kRoleCount; ++r) {
        const std::vector<double> a = low_passed_acceleration(t, Role(r));
        if (Role(r) == Role::Hips) append(s.hips_accel, a);
        // A joint the reference never accelerates (p99 0) would make round-off a spike: 1 cm/s^2 at least.
        const double limit = std::max(2 * ref_p99[size_t(r)], 1.0);
        for (size_t f = 0; f < a.size(); ++f) spike[f] |= a[f] > limit;
    }
    s.accel_frames += (long long)spike.size();
    s.accel_spikes += std::count(spike.begin(), spike.end(), 1);
}

// Mirror/copy: min over 8 transforms and lags within +-0.5 s of the median RMS joint distance
// between the leader's body pose and the transformed partner's. A transform flips the sign of
// the lateral and/or forward coordinate and may swap left and right, so
// |L - T(P)|^2 = |L|^2 + |P|^2 - 2 (sl Lx.Px' + Ly.Py' + sf Lz.Pz'), with P' = P swapped or not:
// three dot products per swap give all four sign choices.
double mirror_distance(const std::vector<BodyPose>& leader, const std::vector<BodyPose>& partner, double dt) {
    const int n = int(std::min(leader.size(), partner.size()));
    const int max_lag = round_frames(0.5, dt);
    auto norm2 = [](const BodyPose& p) {
        double s = 0;
        for (const glm::dvec3& v : p) s += glm::dot(v, v);
        return s;
    };
    std::vector<double> nl(static_cast<size_t>(n)), np(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) {
        nl[size_t(f)] = norm2(leader[size_t(f)]);
        np[size_t(f)] = norm2(partner[size_t(f)]);
    }
    double best = kNaN;
    std::vector<double> d[8];
    for (int lag = -max_lag; lag <= max_lag; ++lag) {
        for (auto& v : d) v.clear();
        for (int f = std::max(0, -lag); f < n && f + lag < n; ++f) {
            const BodyPose& l = leader[size_t(f)];
            const BodyPose& p = partner[size_t(f + lag)];
            for (int swap = 0; swap < 2; ++swap) {
                glm::dvec3 dot(0.0);
                for (int j = 0; j < 12; ++j) dot += l[size_t(j)] * p[size_t((swap && j >= 2) ? (j ^ 1) : j)];
                for (int sign = 0; sign < 4; ++sign) {
                    const double sl = sign & 1 ? -1 : 1, sf = sign & 2 ? -1 : 1;
                    const double sum = nl[size_t(f)] + np[size_t(f + lag)] - 2 * (sl * dot.x + dot.y + sf * dot.z);
                    d[swap * 4 + sign].push_back(std::sqrt(std::max(0.0, sum) / 12));
                }
            }
        }
        for (auto& v : d) {
            if (v.empty()) continue;
            const double m = median(v);
            if (!(m >= best)) best = m;
        }
    }
    return best;
}

DancerSamples measure_dancer(const DancerTrack& t, const std::array<double, kRoleCount>& ref_p99, const std::vector<BodyPose>& poses) {
    DancerSamples s;
    s.frames = t.frames();
    measure_contacts(t, s);
    measure_angles(t, s);
    measure_snippets(poses, t.frame_time, s);
    measure_acceleration(t, ref_p99, s);
    s.kinetic = kinetic_features(t);
    s.geometric = geometric_features(t);
    return s;
}

// The figures of a group of dancers' samples, pooled.
NaturalnessFigures figures_of(const std::vector<const DancerSamples*>& group) {
    DancerSamples all;
    for (const DancerSamples* s : group) {
        for (auto [to, from] : {std::pair{&all.landing_v, &s->landing_v}, {&all.landing_h, &s->landing_h}, {&all.hips_step, &s->hips_step},
                                {&all.foot_pitch, &s->foot_pitch}, {&all.tilt_fwd, &s->tilt_fwd}, {&all.tilt_side, &s->tilt_side},
                                {&all.wrist_speed, &s->wrist_speed}, {&all.snippet_rms, &s->snippet_rms}, {&all.hips_accel, &s->hips_accel}})
            append(*to, *from);
        all.elbow_frames += s->elbow_frames;
        all.elbow_locked += s->elbow_locked;
        all.accel_frames += s->accel_frames;
        all.accel_spikes += s->accel_spikes;
        all.frames += s->frames;
        all.kinetic.insert(all.kinetic.end(), s->kinetic.begin(), s->kinetic.end());
    }
    NaturalnessFigures r;
    r.frames = all.frames;
    r.windows = int(all.kinetic.size());
    r.touchdowns = int(all.landing_v.size());
    r.landing_vertical_cm_s = median(all.landing_v);
    r.landing_horizontal_cm_s = median(all.landing_h);
    r.hips_range_per_step_cm = median(all.hips_step);
    r.foot_pitch_amp_deg = median(all.foot_pitch);
    r.trunk_tilt_forward_deg = median(all.tilt_fwd);
    r.trunk_tilt_side_deg = median(all.tilt_side);
    r.elbow_locked_fraction = all.elbow_frames ? double(all.elbow_locked) / double(all.elbow_frames) : kNaN;
    r.wrist_speed_cm_s = median(all.wrist_speed);
    r.snippet_distance_median_cm = median(all.snippet_rms);
    if (!all.snippet_rms.empty())
        r.copied_snippet_fraction = double(std::count_if(all.snippet_rms.begin(), all.snippet_rms.end(), [](double d) { return d < 1.0; })) /
                                    double(all.snippet_rms.size());
    r.hips_accel_p99_cm_s2 = percentile(all.hips_accel, 99);
    r.accel_spike_fraction = all.accel_frames ? double(all.accel_spikes) / double(all.accel_frames) : kNaN;
    return r;
}

FeatureRows rows_of(const std::vector<const DancerSamples*>& group, FeatureRows DancerSamples::*which) {
    FeatureRows r;
    for (const DancerSamples* s : group) r.insert(r.end(), (s->*which).begin(), (s->*which).end());
    return r;
}

// Keeps both dancers' common frames only.
void trim_to_common_frames(CoupleTrack& c) {
    const size_t n = std::min(c.leader.positions.size(), c.partner.positions.size());
    for (DancerTrack* t : {&c.leader, &c.partner}) {
        t->positions.resize(n);
        t->toe_ends.resize(n);
    }
}

void check_tracks(const std::vector<CoupleTrack>& set, const char* what, double frame_time) {
    if (set.empty()) throw Error(std::string("naturalness: the ") + what + " set is empty (expected at least one couple)");
    const int w = window_length(frame_time);
    for (const CoupleTrack& c : set)
        for (const DancerTrack* t : {&c.leader, &c.partner}) {
            if (std::abs(t->frame_time - frame_time) > 1e-9)
                throw Error(std::string("naturalness: a ") + what + " track has frame time " + std::to_string(t->frame_time) + " s (expected " +
                            std::to_string(frame_time) + " s, one frame rate for all)");
            if (t->frames() < w || t->toe_ends.size() != t->positions.size())
                throw Error(std::string("naturalness: a ") + what + " motion has " + std::to_string(t->frames()) + " frames (expected at least " +
                            std::to_string(w) + ", one 2 s window)");
        }
}

} // namespace

// --- public building blocks ---------------------------------------------------------------

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return kNaN;
    const double pos = std::clamp(q, 0.0, 100.0) / 100.0 * double(v.size() - 1);
    const size_t lo = size_t(std::floor(pos));
    std::nth_element(v.begin(), v.begin() + long(lo), v.end());
    const double a = v[lo];
    if (lo + 1 >= v.size()) return a;
    const double b = *std::min_element(v.begin() + long(lo) + 1, v.end());
    return a + (b - a) * (pos - double(lo));
}

double oscillation_amplitude(const std::vector<double>& x) {
    const size_t n = x.size();
    if (n < 2) return kNaN;
    // Least-squares line through (i, x_i).
    const double mi = double(n - 1) / 2;
    double mx = mean_of(x), sxy = 0, sxx = 0;
    for (size_t i = 0; i < n; ++i) {
        sxy += (double(i) - mi) * (x[i] - mx);
        sxx += (double(i) - mi) * (double(i) - mi);
    }
    const double slope = sxy / sxx;
    std::vector<double> r(n);
    for (size_t i = 0; i < n; ++i) r[i] = x[i] - (mx + slope * (double(i) - mi));
    return (percentile(r, 95) - percentile(r, 5)) / 2;
}

std::vector<double> gaussian_low_pass(const std::vector<double>& x, double sigma) {
    if (!(sigma > 0) || x.empty()) return x;
    const int radius = int(std::ceil(4 * sigma));
    std::vector<double> k(size_t(2 * radius + 1));
    double sum = 0;
    for (int i = -radius; i <= radius; ++i) sum += k[size_t(i + radius)] = std::exp(-0.5 * i * i / (sigma * sigma));
    for (double& v : k) v /= sum;
    const int n = int(x.size());
    // Beyond the ends the signal continues point-reflected (2 x[0] - x[k]): a dancer still moving
    // at the clip's end keeps its velocity instead of stopping dead, which would show as an
    // acceleration spike that is not in the motion.
    auto at = [&](int f) {
        if (n == 1) return x[0];
        if (f < 0) return 2 * x[0] - x[size_t(std::min(-f, n - 1))];
        if (f >= n) return 2 * x[size_t(n - 1)] - x[size_t(std::max(2 * (n - 1) - f, 0))];
        return x[size_t(f)];
    };
    std::vector<double> y(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) {
        double s = 0;
        for (int i = -radius; i <= radius; ++i) s += k[size_t(i + radius)] * at(f + i);
        y[size_t(f)] = s;
    }
    return y;
}

FeatureRows kinetic_features(const DancerTrack& t) {
    const double dt = t.frame_time;
    const int w = window_length(dt), n = t.frames();
    // Per joint, positions in metres, frame-major.
    std::vector<glm::dvec3> x(size_t(n) * kRoleCount);
    for (int f = 0; f < n; ++f)
        for (int r = 0; r < kRoleCount; ++r) x[size_t(f) * kRoleCount + size_t(r)] = t.positions[size_t(f)][size_t(r)] * 0.01;
    FeatureRows rows;
    for (int s : window_starts(n, dt)) {
        std::vector<double> row;
        row.reserve(3 * kRoleCount);
        for (int r = 0; r < kRoleCount; ++r) {
            auto at = [&](int k) -> const glm::dvec3& { return x[size_t(s + k) * kRoleCount + size_t(r)]; };
            auto d1 = [&](int k) { return at(k + 1) - at(k); };
            double ke_h = 0, ke_v = 0, ee = 0;
            // AIST++'s sliding window of 2: differences k in [i-3, i+1], clipped to the window. The
            // sums of differences telescope: sum of x[k+1]-x[k] over [a, b] = x[b+1] - x[a], and of
            // the second differences = d1[b+1] - d1[a].
            for (int i = 1; i < w; ++i) {
                const int a = std::max(0, i - 3), bv = std::min(i + 1, w - 2), ba = std::min(i + 1, w - 3);
                glm::dvec3 v(0.0), acc(0.0);
                if (bv >= a) v = (at(bv + 1) - at(a)) / (double(bv - a + 1) * dt);
                if (ba >= a) acc = (d1(ba + 1) - d1(a)) / (double(ba - a + 1) * dt * dt);
                ke_h += v.x * v.x + v.z * v.z;
                ke_v += v.y * v.y;
                ee += glm::length(acc);
            }
            row.push_back(ke_h / (w - 1));
            row.push_back(ke_v / (w - 1));
            row.push_back(ee / (w - 1));
        }
        rows.push_back(std::move(row));
    }
    return rows;
}

FeatureRows geometric_features(const DancerTrack& t) {
    static const Role bones[12][2] = {{Role::Hips, Role::Chest},          {Role::Chest, Role::Head},          {Role::LeftShoulder, Role::LeftElbow},
                                      {Role::RightShoulder, Role::RightElbow}, {Role::LeftElbow, Role::LeftWrist}, {Role::RightElbow, Role::RightWrist},
                                      {Role::LeftHip, Role::LeftKnee},     {Role::RightHip, Role::RightKnee},  {Role::LeftKnee, Role::LeftAnkle},
                                      {Role::RightKnee, Role::RightAnkle}, {Role::LeftAnkle, Role::LeftToe},   {Role::RightAnkle, Role::RightToe}};
    const int n = t.frames();
    std::vector<std::array<double, 36>> dirs(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) {
        const Facing fr = facing(t, f);
        for (int b = 0; b < 12; ++b) {
            glm::dvec3 d = t.at(f, bones[b][1]) - t.at(f, bones[b][0]);
            const double len = glm::length(d);
            d = len > 1e-9 ? fr.coords(d / len) : glm::dvec3(0.0);
            for (int c = 0; c < 3; ++c) dirs[size_t(f)][size_t(b * 3 + c)] = d[c];
        }
    }
    const int w = window_length(t.frame_time);
    FeatureRows rows;
    for (int s : window_starts(n, t.frame_time)) {
        std::vector<double> row(72, 0.0);
        for (int f = s; f < s + w; ++f)
            for (int c = 0; c < 36; ++c) row[size_t(c)] += dirs[size_t(f)][size_t(c)] / w;
        for (int f = s; f < s + w; ++f)
            for (int c = 0; c < 36; ++c) {
                const double e = dirs[size_t(f)][size_t(c)] - row[size_t(c)];
                row[size_t(36 + c)] += e * e / w;
            }
        for (int c = 36; c < 72; ++c) row[size_t(c)] = std::sqrt(row[size_t(c)]);
        rows.push_back(std::move(row));
    }
    return rows;
}

FeatureRows interaction_features(const DancerTrack& leader, const DancerTrack& partner) {
    const int n = std::min(leader.frames(), partner.frames());
    const double dt = leader.frame_time;
    std::vector<double> dist(static_cast<size_t>(n)), cosf(static_cast<size_t>(n)), lat(static_cast<size_t>(n)), fwd(static_cast<size_t>(n)), wrist(static_cast<size_t>(n));
    std::vector<glm::dvec3> rel(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) {
        const Facing fl = facing(leader, f), fp = facing(partner, f);
        const glm::dvec3 d = partner.at(f, Role::Hips) - leader.at(f, Role::Hips);
        rel[size_t(f)] = d;
        dist[size_t(f)] = std::hypot(d.x, d.z);
        cosf[size_t(f)] = glm::dot(fl.forward, fp.forward);
        lat[size_t(f)] = glm::dot(d, fl.left);
        fwd[size_t(f)] = glm::dot(d, fl.forward);
        double best = 1e300;
        for (Role a : {Role::LeftWrist, Role::RightWrist})
            for (Role b : {Role::LeftWrist, Role::RightWrist}) best = std::min(best, glm::distance(leader.at(f, a), partner.at(f, b)));
        wrist[size_t(f)] = best;
    }
    const int w = window_length(dt);
    FeatureRows rows;
    for (int s : window_starts(n, dt)) {
        std::vector<double> row;
        auto slice = [&](const std::vector<double>& v) { return std::vector<double>(v.begin() + s, v.begin() + s + w); };
        for (const auto* v : {&dist, &cosf, &lat, &fwd, &wrist}) {
            double m, sd;
            mean_std(slice(*v), m, sd);
            row.push_back(m);
            row.push_back(sd);
        }
        double speed = 0;
        std::vector<double> vyl, vyp;
        for (int f = s; f + 1 < s + w; ++f) {
            const glm::dvec3 dv = (rel[size_t(f + 1)] - rel[size_t(f)]) / dt;
            speed += std::hypot(dv.x, dv.z) / (w - 1);
            vyl.push_back((leader.at(f + 1, Role::Hips).y - leader.at(f, Role::Hips).y) / dt);
            vyp.push_back((partner.at(f + 1, Role::Hips).y - partner.at(f, Role::Hips).y) / dt);
        }
        row.push_back(speed);
        row.push_back(pearson(vyl, vyp));
        rows.push_back(std::move(row));
    }
    return rows;
}

DancerTrack dancer_track(const Motion& motion, double frame_time) {
    if (!(frame_time > 0)) throw Error("naturalness: frame time must be > 0 s");
    int joint[kRoleCount];
    for (int r = 0; r < kRoleCount; ++r) joint[r] = find_role(motion.skeleton, Role(r), motion.source);
    DancerTrack t;
    t.frame_time = frame_time;
    const bool same_rate = std::abs(motion.frame_time - frame_time) < 1e-9;
    const int n = same_rate ? motion.frames() : (motion.frames() > 0 ? int(std::floor(motion.duration() / frame_time + 1e-9)) + 1 : 0);
    t.positions.resize(static_cast<size_t>(n));
    t.toe_ends.resize(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) {
        const WorldPose p = same_rate ? motion.world_pose(f) : motion.world_pose(f * frame_time);
        for (int r = 0; r < kRoleCount; ++r) t.positions[size_t(f)][size_t(r)] = p.positions[size_t(joint[r])];
        t.toe_ends[size_t(f)][0] = end_site_position(motion.skeleton, p, joint[int(Role::LeftToe)]);
        t.toe_ends[size_t(f)][1] = end_site_position(motion.skeleton, p, joint[int(Role::RightToe)]);
    }
    return t;
}

NaturalnessResult measure_naturalness(std::vector<CoupleTrack> sample, std::vector<CoupleTrack> reference) {
    if (sample.empty()) throw Error("naturalness: the sample set is empty (expected at least one couple)");
    const double dt = sample[0].leader.frame_time;
    for (auto* set : {&sample, &reference})
        for (CoupleTrack& c : *set) trim_to_common_frames(c);
    check_tracks(sample, "sample", dt);
    check_tracks(reference, "reference", dt);

    // Reference: window features per role, couple interaction, low-passed acceleration p99 per joint.
    FeatureRows ref_k[2], ref_g[2], ref_i;
    std::vector<const DancerTrack*> ref_dancers;
    for (const CoupleTrack& c : reference) {
        for (int d = 0; d < 2; ++d) {
            const DancerTrack& t = d == 0 ? c.leader : c.partner;
            ref_dancers.push_back(&t);
            for (auto&& [to, rows] : {std::pair{&ref_k[d], kinetic_features(t)}, {&ref_g[d], geometric_features(t)}}) to->insert(to->end(), rows.begin(), rows.end());
        }
        const FeatureRows ri = interaction_features(c.leader, c.partner);
        ref_i.insert(ref_i.end(), ri.begin(), ri.end());
    }
    const std::array<double, kRoleCount> ref_p99 = reference_accel_p99(ref_dancers);

    std::vector<DancerSamples> dancers;  // leader, partner, leader, partner, ...
    dancers.reserve(sample.size() * 2);
    FeatureRows sample_i;
    std::vector<double> hip_std, mirror;
    for (const CoupleTrack& c : sample) {
        const std::vector<BodyPose> pl = body_poses(c.leader), pp = body_poses(c.partner);
        dancers.push_back(measure_dancer(c.leader, ref_p99, pl));
        dancers.push_back(measure_dancer(c.partner, ref_p99, pp));
        const FeatureRows ri = interaction_features(c.leader, c.partner);
        for (const auto& r : ri) hip_std.push_back(r[1]);
        sample_i.insert(sample_i.end(), ri.begin(), ri.end());
        mirror.push_back(mirror_distance(pl, pp, dt));
    }
    std::vector<const DancerSamples*> all, leaders, partners;
    for (size_t i = 0; i < dancers.size(); ++i) {
        all.push_back(&dancers[i]);
        (i % 2 == 0 ? leaders : partners).push_back(&dancers[i]);
    }
    auto pooled = [](const FeatureRows& a, const FeatureRows& b) {
        FeatureRows r = a;
        r.insert(r.end(), b.begin(), b.end());
        return r;
    };

    NaturalnessResult res;
    res.reference_windows = int(ref_k[0].size() + ref_k[1].size());
    res.couple = figures_of(all);
    res.leader = figures_of(leaders);
    res.partner = figures_of(partners);
    res.couple.fid_k = z_scored_fid(rows_of(all, &DancerSamples::kinetic), pooled(ref_k[0], ref_k[1]));
    res.couple.fid_g = z_scored_fid(rows_of(all, &DancerSamples::geometric), pooled(ref_g[0], ref_g[1]));
    res.couple.fid_i = z_scored_fid(sample_i, ref_i);
    res.leader.fid_k = z_scored_fid(rows_of(leaders, &DancerSamples::kinetic), ref_k[0]);
    res.leader.fid_g = z_scored_fid(rows_of(leaders, &DancerSamples::geometric), ref_g[0]);
    res.partner.fid_k = z_scored_fid(rows_of(partners, &DancerSamples::kinetic), ref_k[1]);
    res.partner.fid_g = z_scored_fid(rows_of(partners, &DancerSamples::geometric), ref_g[1]);
    res.couple.hip_distance_std_cm = median(hip_std);
    // One number per couple; for a set, the median of its couples.
    res.couple.mirror_rms_cm = median(mirror);
    return res;
}

NaturalnessResult measure_naturalness(const std::vector<Couple>& sample, const std::vector<Couple>& reference) {
    if (sample.empty()) throw Error("naturalness: the sample set is empty (expected at least one couple)");
    for (const auto* set : {&sample, &reference})
        for (const Couple& c : *set)
            if (!c.leader || !c.partner) throw Error("naturalness: a couple without a leader or a partner motion");
    const double dt = sample[0].leader->frame_time;
    auto tracks = [dt](const std::vector<Couple>& set) {
        std::vector<CoupleTrack> t;
        t.reserve(set.size());
        for (const Couple& c : set) t.push_back({dancer_track(*c.leader, dt), dancer_track(*c.partner, dt)});
        return t;
    };
    return measure_naturalness(tracks(sample), tracks(reference));  // moved: no copies
}

} // namespace duet::stepspace
