// naturalness: each figure on synthetic motion whose answer is known.
#include <doctest/doctest.h>

#include "duet/bvh.h"
#include "naturalness.h"
#include "procedural_steps.h"

#include "test_support.h"
#include "duet/builtin_skeleton.h"
#include "duet/error.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>

using namespace duet;
using namespace duet::stepspace;
using glm::dvec3;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kFps = 60;

// A dancer standing facing +z (left = +x), feet flat, elbows bent about 150 degrees.
DancerTrack standing(int frames) {
    DancerTrack t;
    t.frame_time = 1 / kFps;
    std::array<dvec3, kRoleCount> p;
    auto set = [&](Role r, dvec3 v) { p[size_t(r)] = v; };
    set(Role::Hips, {0, 95, 0});
    set(Role::Spine, {0, 105, 0});
    set(Role::Chest, {0, 120, 0});
    set(Role::Neck, {0, 140, 0});
    set(Role::Neck1, {0, 145, 0});
    set(Role::Head, {0, 155, 0});
    for (int side = 0; side < 2; ++side) {
        const double x = side == 0 ? 1 : -1;
        set(side ? Role::RightHip : Role::LeftHip, {10 * x, 90, 0});
        set(side ? Role::RightKnee : Role::LeftKnee, {10 * x, 50, 0});
        set(side ? Role::RightAnkle : Role::LeftAnkle, {10 * x, 10, 0});
        set(side ? Role::RightToe : Role::LeftToe, {10 * x, 3, 12});
        set(side ? Role::RightShoulder : Role::LeftShoulder, {18 * x, 140, 0});
        set(side ? Role::RightElbow : Role::LeftElbow, {20 * x, 112, 0});
        set(side ? Role::RightWrist : Role::LeftWrist, {20 * x, 90, 12});
    }
    t.positions.assign(size_t(frames), p);
    t.toe_ends.assign(size_t(frames), {dvec3(10, 0, 18), dvec3(-10, 0, 18)});
    return t;
}

// Moves the listed roles (and the toe end of `toe_end_side`, -1 for none) by offset(time).
void move(DancerTrack& t, std::initializer_list<Role> roles, int toe_end_side, const std::function<dvec3(double)>& offset) {
    for (int f = 0; f < t.frames(); ++f) {
        const dvec3 d = offset(f * t.frame_time);
        for (Role r : roles) t.positions[size_t(f)][size_t(r)] += d;
        if (toe_end_side >= 0) t.toe_ends[size_t(f)][size_t(toe_end_side)] += d;
    }
}

const std::initializer_list<Role> kLeftFoot = {Role::LeftAnkle, Role::LeftToe};
const std::initializer_list<Role> kRightFoot = {Role::RightAnkle, Role::RightToe};

// Stepping in place with forward swings: each foot swings 0.3 s per 1 s cycle (left from 0.1 s,
// right from 0.6 s), rising and sinking at 40 cm/s (6 cm high) while moving forward at 30 cm/s;
// it stands still between swings. Both feet travel forward by 9 cm per cycle.
dvec3 swing(double t, double start) {
    const double cycle = std::floor(t);
    const double u = t - cycle - start;
    const double done = 9 * cycle + (t - cycle >= start + 0.3 ? 9 : 0);
    if (u < 0 || u >= 0.3) return {0, 0, done};
    const double h = u < 0.15 ? 40 * u : 40 * (0.3 - u);
    return {0, h, 9 * cycle + 30 * u};
}

DancerTrack stepping(int frames, double hip_bob) {
    DancerTrack t = standing(frames);
    move(t, kLeftFoot, 0, [](double s) { return swing(s, 0.1); });
    move(t, kRightFoot, 1, [](double s) { return swing(s, 0.6); });
    // The body follows the feet forward at their mean speed and bobs twice a cycle.
    move(t, {Role::Hips, Role::Spine, Role::Chest, Role::Neck, Role::Neck1, Role::Head, Role::LeftHip, Role::RightHip, Role::LeftKnee,
             Role::RightKnee, Role::LeftShoulder, Role::RightShoulder, Role::LeftElbow, Role::RightElbow, Role::LeftWrist, Role::RightWrist},
         -1, [hip_bob](double s) { return dvec3(0, hip_bob * std::sin(2 * kPi * 2 * s), 9 * s); });
    return t;
}

// Reflection through the plane z = 100, left and right exchanged: the leader's mirror image facing him.
DancerTrack mirrored(const DancerTrack& t) {
    static const std::pair<Role, Role> pairs[] = {{Role::LeftHip, Role::RightHip},           {Role::LeftKnee, Role::RightKnee},
                                                  {Role::LeftAnkle, Role::RightAnkle},       {Role::LeftToe, Role::RightToe},
                                                  {Role::LeftShoulder, Role::RightShoulder}, {Role::LeftElbow, Role::RightElbow},
                                                  {Role::LeftWrist, Role::RightWrist}};
    DancerTrack m = t;
    auto reflect = [](dvec3 v) { return dvec3(v.x, v.y, 200 - v.z); };
    for (int f = 0; f < t.frames(); ++f) {
        auto& p = m.positions[size_t(f)];
        for (auto& v : p) v = reflect(v);
        for (auto [a, b] : pairs) std::swap(p[size_t(a)], p[size_t(b)]);
        m.toe_ends[size_t(f)] = {reflect(t.toe_ends[size_t(f)][1]), reflect(t.toe_ends[size_t(f)][0])};
    }
    return m;
}

std::vector<double> sine(int n, double amplitude, double hz, double trend_per_frame) {
    std::vector<double> x(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) x[size_t(f)] = amplitude * std::sin(2 * kPi * hz * f / kFps + 0.3) + trend_per_frame * f;
    return x;
}

NaturalnessFigures couple_figures(const DancerTrack& leader, const DancerTrack& partner, const std::vector<CoupleTrack>& reference) {
    return measure_naturalness(std::vector<CoupleTrack>{{leader, partner}}, reference).couple;
}

} // namespace

TEST_CASE("oscillation amplitude of a sine with a trend, and percentiles") {
    for (double hz : {0.75, 1.5, 3.0}) {
        const double a = oscillation_amplitude(sine(120, 3, hz, 0.25));
        CHECK(a >= 0.98 * 3);
        CHECK(a <= 1.06 * 3);
    }
    CHECK(oscillation_amplitude(std::vector<double>(120, 5.0)) == doctest::Approx(0).epsilon(1e-12));
    CHECK(percentile({1, 2, 3, 4, 5}, 50) == 3);
    CHECK(percentile({1, 2, 3, 4, 5}, 25) == 2);
    CHECK(percentile({0, 10}, 90) == doctest::Approx(9));
    CHECK(std::isnan(percentile({}, 50)));
}

TEST_CASE("Gaussian low-pass keeps lines and slow sines, removes frame-to-frame noise") {
    std::vector<double> line(50);
    for (size_t i = 0; i < line.size(); ++i) line[i] = 3 + 2 * double(i);
    const std::vector<double> l = gaussian_low_pass(line, 1.5);
    for (size_t i = 0; i < line.size(); ++i) CHECK(l[i] == doctest::Approx(line[i]));  // ends too: no false acceleration
    std::vector<double> zigzag(50);
    for (size_t i = 0; i < zigzag.size(); ++i) zigzag[i] = i % 2 ? 1 : -1;
    const std::vector<double> z = gaussian_low_pass(zigzag, 1.5);
    for (size_t i = 10; i < 40; ++i) CHECK(std::abs(z[i]) < 0.01);
    // A 1 Hz sine passes with the Gaussian's gain exp(-(2 pi f sigma)^2 / 2), sigma = 1.5 / 60 s: 0.988.
    const double gain = std::exp(-0.5 * std::pow(2 * kPi * 1.5 / kFps, 2));
    const std::vector<double> s = sine(600, 10, 1, 0), sl = gaussian_low_pass(s, 1.5);
    for (size_t i = 10; i + 10 < s.size(); ++i) CHECK(sl[i] == doctest::Approx(gain * s[i]).epsilon(0.001));  // away from the ends
}

TEST_CASE("Frechet distance: identical sets, a shifted mean, a scaled spread") {
    FeatureRows a;
    for (int i = 0; i < 40; ++i) a.push_back({std::sin(i * 1.3), std::cos(i * 0.7) * 2, double(i % 5), std::sin(i * 0.11) * 0.5});
    CHECK(frechet_distance(a, a) == doctest::Approx(0).epsilon(1e-9));
    FeatureRows shifted = a;
    for (auto& r : shifted) {
        r[0] += 3;
        r[2] -= 4;
    }
    CHECK(frechet_distance(a, shifted) == doctest::Approx(25).epsilon(1e-9));
    // b = 2 (a - mean) + mean: C2 = 4 C1, so FID = tr(C1 + 4 C1 - 4 C1) = tr(C1).
    double mean[4] = {0, 0, 0, 0}, trace = 0;
    for (const auto& r : a)
        for (int j = 0; j < 4; ++j) mean[j] += r[size_t(j)] / double(a.size());
    FeatureRows wide = a;
    for (auto& r : wide)
        for (int j = 0; j < 4; ++j) {
            trace += (r[size_t(j)] - mean[j]) * (r[size_t(j)] - mean[j]) / double(a.size() - 1);
            r[size_t(j)] = 2 * (r[size_t(j)] - mean[j]) + mean[j];
        }
    CHECK(frechet_distance(a, wide) == doctest::Approx(trace).epsilon(1e-9));
    CHECK_THROWS_AS(frechet_distance(a, FeatureRows{a[0]}), Error);
}

TEST_CASE("z-scored FID counts a mean shift in reference standard deviations") {
    FeatureRows ref;
    for (int i = 0; i < 60; ++i) ref.push_back({100 + 10 * std::sin(i * 0.9), 0.01 * std::cos(i * 1.7)});
    double m[2] = {0, 0}, sd[2] = {0, 0};
    for (const auto& r : ref)
        for (int j = 0; j < 2; ++j) m[j] += r[size_t(j)] / 60;
    for (const auto& r : ref)
        for (int j = 0; j < 2; ++j) sd[j] += (r[size_t(j)] - m[j]) * (r[size_t(j)] - m[j]) / 60;
    FeatureRows s = ref;
    for (auto& r : s) {
        r[0] += 2 * std::sqrt(sd[0]);  // 2 std
        r[1] += 3 * std::sqrt(sd[1]);  // 3 std: both count alike whatever their units
    }
    CHECK(z_scored_fid(s, ref) == doctest::Approx(13).epsilon(1e-6));
    CHECK(z_scored_fid(ref, ref) == doctest::Approx(0).epsilon(1e-9));
}

TEST_CASE("a duet measured against itself: every FID near 0") {
    const DancerTrack l = stepping(600, 1), p = mirrored(stepping(600, 0.5));
    const std::vector<CoupleTrack> ref = {{l, p}};
    const NaturalnessResult r = measure_naturalness(ref, ref);
    // Not exactly 0: square roots of near-singular covariances (few distinct windows) carry round-off.
    CHECK(std::abs(r.couple.fid_k) < 1e-4);
    CHECK(std::abs(r.couple.fid_g) < 1e-4);
    CHECK(std::abs(r.couple.fid_i) < 1e-4);
    CHECK(std::abs(r.leader.fid_k) < 1e-4);
    CHECK(r.couple.windows == 2 * 17);  // 10 s: windows at 0, 0.5, ..., 8 s, for both dancers
    // A different dancer scores worse.
    const NaturalnessResult other = measure_naturalness(std::vector<CoupleTrack>{{stepping(600, 4), p}}, ref);
    CHECK(other.leader.fid_k > 1);
}

TEST_CASE("landing speeds and the hips' range per step") {
    const DancerTrack l = stepping(600, 1);
    const NaturalnessFigures f = couple_figures(l, mirrored(l), {{l, mirrored(l)}});
    // Each foot lands at 40 cm/s down and 30 cm/s forward and stops; contact starts a frame
    // later (the central-difference speed at the landing frame is still 15 cm/s), so the 3
    // frames before it average (40 + 40 + 20) / 3 down and (30 + 30 + 15) / 3 forward.
    CHECK(f.landing_vertical_cm_s == doctest::Approx(100.0 / 3).epsilon(0.02));
    CHECK(f.landing_horizontal_cm_s == doctest::Approx(25).epsilon(0.02));
    CHECK(f.touchdowns == 2 * 2 * 10);  // both dancers, two steps per cycle, 10 cycles
    // Touch-downs are 0.5 s apart: one whole period of the 2 Hz bob, peak to peak 2 cm.
    CHECK(f.hips_range_per_step_cm == doctest::Approx(2).epsilon(0.01));
    CHECK(f.copied_snippet_fraction == doctest::Approx(1));  // a 1 s cycle repeats exactly
}

TEST_CASE("heel-toe roll, trunk tilt, locked elbows and wrist speed") {
    DancerTrack t = standing(600);
    // Toes tip 15 degrees up and down at 1.5 Hz about the ankles; the trunk tilts 5 degrees forward and back at 1 Hz.
    for (int f = 0; f < t.frames(); ++f) {
        const double time = f / kFps;
        const double pitch = 15 * kPi / 180 * std::sin(2 * kPi * 1.5 * time), tilt = 5 * kPi / 180 * std::sin(2 * kPi * time);
        auto& p = t.positions[size_t(f)];
        for (auto [ankle, toe] : {std::pair{Role::LeftAnkle, Role::LeftToe}, {Role::RightAnkle, Role::RightToe}})
            p[size_t(toe)] = p[size_t(ankle)] + dvec3(0, 12 * std::sin(pitch), 12 * std::cos(pitch));
        p[size_t(Role::Chest)] = p[size_t(Role::Hips)] + dvec3(0, 25 * std::cos(tilt), 25 * std::sin(tilt));
    }
    DancerTrack straight = standing(600);
    // Straight arms: wrists right below elbows below shoulders; the wrists circle the chest
    // (10 cm radius, 1 Hz: 62.8 cm/s) in the bent-arm dancer.
    move(straight, {Role::LeftElbow}, -1, [](double) { return dvec3(-2, 0, 0); });
    move(straight, {Role::LeftWrist}, -1, [](double) { return dvec3(-2, -5, -12); });
    move(straight, {Role::RightElbow}, -1, [](double) { return dvec3(2, 0, 0); });
    move(straight, {Role::RightWrist}, -1, [](double) { return dvec3(2, -5, -12); });
    move(t, {Role::LeftWrist, Role::RightWrist}, -1, [](double s) { return 10.0 * dvec3(std::cos(2 * kPi * s), std::sin(2 * kPi * s), 0); });
    const std::vector<CoupleTrack> ref = {{t, mirrored(t)}};
    const NaturalnessResult r = measure_naturalness(std::vector<CoupleTrack>{{t, straight}}, ref);
    CHECK(r.leader.foot_pitch_amp_deg >= 0.98 * 15);
    CHECK(r.leader.foot_pitch_amp_deg <= 1.06 * 15);
    CHECK(r.partner.foot_pitch_amp_deg == doctest::Approx(0));
    // The window's least-squares line takes a slope out of a whole-period sine: up to 1.065 A at 1 Hz.
    CHECK(r.leader.trunk_tilt_forward_deg >= 0.98 * 5);
    CHECK(r.leader.trunk_tilt_forward_deg <= 1.07 * 5);
    CHECK(r.leader.trunk_tilt_side_deg == doctest::Approx(0));
    CHECK(r.leader.elbow_locked_fraction == 0);
    CHECK(r.partner.elbow_locked_fraction == 1);
    CHECK(r.couple.elbow_locked_fraction == doctest::Approx(0.5));
    CHECK(r.leader.wrist_speed_cm_s == doctest::Approx(2 * kPi * 10).epsilon(0.01));
    CHECK(r.partner.wrist_speed_cm_s == doctest::Approx(0));
}

TEST_CASE("copied snippets: a repeated cycle is all copies, a drifting pose none") {
    const DancerTrack cycle = stepping(1200, 1);
    DancerTrack drifting = cycle;
    // The wrists drift 5 cm/s: snippets 1 s or more apart differ by >= 5 cm at both wrists (RMS >= 2 cm).
    move(drifting, {Role::LeftWrist, Role::RightWrist}, -1, [](double s) { return dvec3(0, 5 * s, 0); });
    const NaturalnessResult r = measure_naturalness(std::vector<CoupleTrack>{{cycle, drifting}}, {{cycle, mirrored(cycle)}});
    CHECK(r.leader.copied_snippet_fraction == doctest::Approx(1));
    CHECK(r.leader.snippet_distance_median_cm < 1e-6);
    CHECK(r.partner.copied_snippet_fraction == 0);
    CHECK(r.partner.snippet_distance_median_cm > 1.5);
}

TEST_CASE("partner vs the leader's mirror image: a mirror, a lagged copy, another dance") {
    const DancerTrack l = stepping(600, 1);
    const std::vector<CoupleTrack> ref = {{l, mirrored(l)}};
    CHECK(couple_figures(l, mirrored(l), ref).mirror_rms_cm < 1e-3);
    // The same dance 0.25 s later, turned around and 80 cm away: one of the 8 transforms and a lag within 0.5 s.
    DancerTrack copy = l;
    for (int f = 0; f < copy.frames(); ++f) {
        const int src = std::max(0, f - 15);
        for (int r = 0; r < kRoleCount; ++r) copy.positions[size_t(f)][size_t(r)] = dvec3(-1, 1, -1) * l.positions[size_t(src)][size_t(r)] + dvec3(0, 0, 80);
        for (int s = 0; s < 2; ++s) copy.toe_ends[size_t(f)][size_t(s)] = dvec3(-1, 1, -1) * l.toe_ends[size_t(src)][size_t(s)] + dvec3(0, 0, 80);
    }
    CHECK(couple_figures(l, copy, ref).mirror_rms_cm < 0.5);  // only the first 15 frames differ
    // Arms raised overhead: the pose differs by about 40 cm at 4 of 12 joints whatever the transform.
    DancerTrack raised = mirrored(l);
    move(raised, {Role::LeftElbow, Role::RightElbow}, -1, [](double) { return dvec3(0, 50, 0); });
    move(raised, {Role::LeftWrist, Role::RightWrist}, -1, [](double) { return dvec3(0, 90, 0); });
    CHECK(couple_figures(l, raised, ref).mirror_rms_cm > 20);
}

TEST_CASE("low-passed hips acceleration and acceleration spikes") {
    DancerTrack sway = standing(600);
    // The whole body sways 10 cm at 1 Hz sideways: acceleration amplitude 10 (2 pi)^2 = 395 cm/s^2.
    move(sway, {Role::Hips, Role::Spine, Role::Chest, Role::Neck, Role::Neck1, Role::Head, Role::LeftHip, Role::RightHip, Role::LeftKnee,
                Role::RightKnee, Role::LeftAnkle, Role::RightAnkle, Role::LeftToe, Role::RightToe, Role::LeftShoulder, Role::RightShoulder,
                Role::LeftElbow, Role::RightElbow, Role::LeftWrist, Role::RightWrist},
         -1, [](double s) { return dvec3(10 * std::sin(2 * kPi * s), 0, 0); });
    const std::vector<CoupleTrack> ref = {{sway, mirrored(sway)}};
    const NaturalnessFigures smooth = couple_figures(sway, mirrored(sway), ref);
    const double gain = std::exp(-0.5 * std::pow(2 * kPi * 1.5 / kFps, 2));  // of the low-pass at 1 Hz
    CHECK(smooth.hips_accel_p99_cm_s2 == doctest::Approx(gain * 10 * 4 * kPi * kPi).epsilon(0.005));
    CHECK(smooth.accel_spike_fraction == 0);
    // The hips jump 20 cm at one frame: the frames around it exceed twice the reference p99.
    DancerTrack jump = sway;
    move(jump, {Role::Hips}, -1, [](double s) { return dvec3(s >= 5 ? 20 : 0, 0, 0); });
    const NaturalnessResult r = measure_naturalness(std::vector<CoupleTrack>{{jump, mirrored(sway)}}, ref);
    CHECK(r.leader.accel_spike_fraction > 2.0 / 598);
    CHECK(r.leader.accel_spike_fraction < 20.0 / 598);
    CHECK(r.partner.accel_spike_fraction == 0);
    CHECK(r.leader.hips_accel_p99_cm_s2 > 2 * smooth.hips_accel_p99_cm_s2);
}

TEST_CASE("hip-to-hip distance std within 2 s windows") {
    const DancerTrack l = standing(600);
    DancerTrack p = mirrored(l);
    // The partner moves 10 cm in and out with a 2 s period: over a whole period the std is 10 / sqrt 2.
    move(p, {Role::Hips}, -1, [](double s) { return dvec3(0, 0, 10 * std::sin(kPi * s)); });
    CHECK(couple_figures(l, p, {{l, p}}).hip_distance_std_cm == doctest::Approx(10 / std::sqrt(2.0)).epsilon(1e-6));
    CHECK(couple_figures(l, mirrored(l), {{l, p}}).hip_distance_std_cm == doctest::Approx(0));
}

TEST_CASE("motions: roles found by CMU name, missing joints and short motions refused") {
    Motion m;
    m.skeleton = builtin_skeleton();
    m.resize(180);
    const DancerTrack t = dancer_track(m, 1 / kFps);
    CHECK(t.frames() == 180);
    CHECK(t.at(0, Role::LeftWrist) == m.world_pose(0).positions[size_t(m.skeleton.index("LeftHand"))]);
    // Resampled at 30 fps: every second frame.
    CHECK(dancer_track(m, 2 / kFps).frames() == 90);
    const std::vector<Couple> couple = {{&m, &m}};
    CHECK(measure_naturalness(couple, couple).couple.frames == 360);

    Motion short_motion = m;
    short_motion.resize(100);
    CHECK_THROWS_WITH_AS(measure_naturalness(std::vector<Couple>{{&short_motion, &m}}, couple), doctest::Contains("one 2 s window"), Error);
    Motion armless = m;
    for (auto& j : armless.skeleton.joints)
        if (j.name == "LeftForeArm") j.name = "LeftLowerLimb";
    CHECK_THROWS_WITH_AS(dancer_track(armless, 1 / kFps), doctest::Contains("LeftForeArm"), Error);
    CHECK_THROWS_WITH_AS(measure_naturalness(couple, std::vector<Couple>{}), doctest::Contains("reference set is empty"), Error);
}

TEST_CASE("the CMU salsa couples: real vs real, and the time of a 3-minute duet" * doctest::test_suite("needs_mocap")) {
    const std::string dir = test::require_shared("mocap/cmu_60_08_salsa_leader.bvh") + "/mocap/";
    std::vector<Motion> clips;
    for (int i = 1; i <= 8; ++i) {
        const std::string nn = (i < 10 ? "0" : "") + std::to_string(i);
        clips.push_back(read_bvh(dir + "cmu_60_" + nn + "_salsa_leader.bvh"));
        clips.push_back(read_bvh(dir + "cmu_61_" + nn + "_salsa_follower.bvh"));
    }
    std::vector<Couple> a, b;
    for (size_t i = 0; i < 8; ++i) (i < 4 ? a : b).push_back({&clips[2 * i], &clips[2 * i + 1]});
    const NaturalnessFigures f = measure_naturalness(a, b).couple;
    MESSAGE("real 01-04 vs 05-08: FID_k " << f.fid_k << " FID_g " << f.fid_g << " FID_i " << f.fid_i << ", landing " << f.landing_vertical_cm_s
                                          << " / " << f.landing_horizontal_cm_s << " cm/s, hips per step " << f.hips_range_per_step_cm
                                          << " cm, roll " << f.foot_pitch_amp_deg << " deg, copies " << f.copied_snippet_fraction);
    // Real couples meet the goals of issue 15 (FID_k and FID_g of 01-04 against 05-08 do not:
    // pair 02's kinetic and pair 01's crouch windows lie outside 05-08; they are printed above).
    CHECK(f.fid_i < 2.5);
    CHECK(f.landing_vertical_cm_s < 25);
    CHECK(f.hips_range_per_step_cm > 1.2);
    CHECK(f.hips_range_per_step_cm < 3.5);
    CHECK(f.foot_pitch_amp_deg > 12);
    CHECK(f.elbow_locked_fraction < 0.05);
    CHECK(f.copied_snippet_fraction < 0.05);
    CHECK(f.mirror_rms_cm > 10);

    // Speed: a 3-minute duet (pair 01 repeated to 180 s) against the reference 01-08.
    auto extend = [](const Motion& m, int frames) {
        Motion r = m;
        r.resize(frames);
        const size_t nj = size_t(m.joints());
        for (int f = m.frames(); f < frames; ++f) {
            r.root_positions[size_t(f)] = m.root_positions[size_t(f % m.frames())];
            for (size_t j = 0; j < nj; ++j) r.rotations[size_t(f) * nj + j] = m.rotations[size_t(f % m.frames()) * nj + j];
        }
        return r;
    };
    const Motion l3 = extend(clips[0], 180 * 60), p3 = extend(clips[1], 180 * 60);
    std::vector<Couple> all = a;
    all.insert(all.end(), b.begin(), b.end());
    const auto t0 = std::chrono::steady_clock::now();
    measure_naturalness(std::vector<Couple>{{&l3, &p3}}, all);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    MESSAGE("naturalness of a 3-minute duet against 8 reference couples: " << seconds << " s");
}
