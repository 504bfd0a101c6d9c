// naturalness.h: how much a synthesized duet moves like real couples (issue 15, item 1).
//
// A duet (leader and partner, cm, Y up, one world frame) is measured against a reference set
// of real couples. The definitions are those of issue 15's table, in short:
//  - windows 2 s long, hop 0.5 s, complete windows only;
//  - facing frame: forward f = up x (left hip -> right hip) made horizontal, left l = up x f;
//  - body pose: 12 joints minus the hips in the facing frame, scaled to an 83 cm leg;
//  - amp(x): remove a window's least-squares line, (p95 - p5) / 2; median over windows;
//  - contacts: a foot's lowest point (ankle, toe, toe end) < 5 cm above the floor (2nd
//    percentile of that dancer's lowest foot points) and < 15 cm/s horizontally for >= 3
//    frames, gaps of <= 2 frames bridged while the foot stays below 5 cm; a touch-down is the
//    first frame of a contact (not frame 0).
// Couple figures pool both dancers (and every couple of a set): all frames, windows and events.
// Every motion is sampled at the first sample leader's frame rate (reference clips at another
// rate are resampled by interpolating their poses), so sets of any frame rates compare.
#pragma once

#include "duet/motion.h"

#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace duet::stepspace {

struct Couple {
    const Motion* leader = nullptr;
    const Motion* partner = nullptr;
};

// The 20 joints of FID_k and the acceleration figures, in this order, and the toe end.
enum class Role : int {
    Hips, LeftHip, LeftKnee, LeftAnkle, LeftToe, RightHip, RightKnee, RightAnkle, RightToe,
    Spine, Chest, Neck, Neck1, Head, LeftShoulder, LeftElbow, LeftWrist, RightShoulder, RightElbow, RightWrist,
    Count
};
constexpr int kRoleCount = int(Role::Count);

// One dancer's world joint positions per frame (cm), at a fixed frame time: what every measure reads.
struct DancerTrack {
    double frame_time = 1.0 / 60.0;
    // positions[f][role]
    std::vector<std::array<glm::dvec3, kRoleCount>> positions;
    // End of the toe (the toe joint's End Site, or the toe joint when it has none), per foot [left, right].
    std::vector<std::array<glm::dvec3, 2>> toe_ends;
    int frames() const { return int(positions.size()); }
    const glm::dvec3& at(int frame, Role r) const { return positions[size_t(frame)][size_t(r)]; }
};

// The track of a motion sampled every `frame_time` seconds over its duration; throws duet::Error
// naming the role and the candidate joint names when a joint is missing.
DancerTrack dancer_track(const Motion& motion, double frame_time);

struct CoupleTrack {
    DancerTrack leader, partner;
};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The figures of one set (couple: both dancers pooled; per dancer: that dancer only, and the
// couple-only figures stay NaN). NaN = could not be measured (e.g. no touch-down).
struct NaturalnessFigures {
    double fid_k = kNaN, fid_g = kNaN, fid_i = kNaN;
    double landing_vertical_cm_s = kNaN, landing_horizontal_cm_s = kNaN;  // medians over touch-downs
    int touchdowns = 0;
    double hips_range_per_step_cm = kNaN;       // median peak-to-peak between touch-downs 0.2-1 s apart
    double foot_pitch_amp_deg = kNaN;           // heel-toe roll
    double trunk_tilt_forward_deg = kNaN, trunk_tilt_side_deg = kNaN;
    double elbow_locked_fraction = kNaN;        // share of elbow frames > 170 deg
    double wrist_speed_cm_s = kNaN;             // relative to the chest, median
    double copied_snippet_fraction = kNaN;      // 0.4 s snippets with a copy < 1 cm RMS
    double snippet_distance_median_cm = kNaN;
    double mirror_rms_cm = kNaN;                // partner vs transformed leader, best transform and lag
    double hips_accel_p99_cm_s2 = kNaN;         // after the Gaussian low-pass
    double accel_spike_fraction = kNaN;         // frames with a joint > 2x its reference p99 (low-passed)
    double hip_distance_std_cm = kNaN;          // within 2 s windows, median
    int windows = 0;                            // 2 s windows measured (both dancers for couple figures)
    int frames = 0;
};

struct NaturalnessResult {
    NaturalnessFigures couple, leader, partner;
    int reference_windows = 0;  // couple windows of the reference (each dancer counted)
};

// Measures a set of couples (usually one duet) against the reference set. Throws duet::Error when
// a set is empty, a motion lacks a joint, or a motion is shorter than one 2 s window.
NaturalnessResult measure_naturalness(const std::vector<Couple>& sample, const std::vector<Couple>& reference);
// The same on tracks (all at one frame time): what the Motion version runs after sampling.
// Taken by value: each couple is cut to its dancers' common frames.
NaturalnessResult measure_naturalness(std::vector<CoupleTrack> sample, std::vector<CoupleTrack> reference);

// --- the building blocks, exposed for the unit tests ---

using FeatureRows = std::vector<std::vector<double>>;  // one row of features per window

// Fréchet distance between the Gaussians fitted to two sets of rows (same width, >= 2 rows each).
double frechet_distance(const FeatureRows& a, const FeatureRows& b);
// Both sets z-scored with the mean and std of `reference` (std 0 counts as 1), then frechet_distance.
double z_scored_fid(const FeatureRows& sample, const FeatureRows& reference);

// Per 2 s window: the 60 kinetic, 72 geometric features of one dancer, the 12 interaction features of a couple.
FeatureRows kinetic_features(const DancerTrack& t);
FeatureRows geometric_features(const DancerTrack& t);
FeatureRows interaction_features(const DancerTrack& leader, const DancerTrack& partner);

// amp() of one window's samples.
double oscillation_amplitude(const std::vector<double>& x);
// Gaussian low-pass (sigma in frames; the signal continues point-reflected beyond its ends).
std::vector<double> gaussian_low_pass(const std::vector<double>& x, double sigma);
// Linear-interpolated percentile (q in [0, 100]) of values; NaN when empty.
double percentile(std::vector<double> values, double q);

} // namespace duet::stepspace
