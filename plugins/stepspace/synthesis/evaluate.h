// evaluate.h: how well motions dance their footplans, and how a couple keeps together.
//
// Per dancer, against its footplan (when given):
//  - placement at touch-down: at the first frame at or after each planned touch-down, the
//    foot's floor placement (the ankle projected on the floor; heading of ankle -> toe) against f1;
//    a pivot step (duet::pivot_steps), which lands short of f1's heading and turns on its ball
//    (leg_plant.h), is placed by its ball: the toe at touch-down against pivot_ball(f1), and
//    its heading is taken at the stance's end (the last frame before the foot's next lift-off);
//  - touch-down timing: the touch-down found in the motion by footstep detection
//    (contacts.h, thresholds from the motion itself), the contact of that foot starting nearest
//    the plan's, against the beat's time; steps with no contact starting within 0.25 s count as
//    missed. The touch-down is the contact's first frame in which the foot is at rest (ankle
//    and toe within 0.05 cm of where they stand two frames into the contact): the detector's start can be a
//    frame early (a foot coming straight down barely moves horizontally) or late (its speed is
//    a central difference);
//  - slide: the horizontal path length of the foot's contact point (per frame, the lower of ankle
//    and toe) during each planned stance (the frames from a touch-down, or time 0, to the foot's
//    next lift-off, or the end): a heel rising about a still ball does not slide. A pivot
//    stance's is the ball's (the toe's) path throughout: a foot turning on it does not slide.
// Without a footplan (reference clips) the stances are the detected contacts, and with a song
// each contact's start is compared with its nearest beat.
// Always: root drift (the root's horizontal distance from its first to its last frame), root
// wander (the largest such distance), heading drift (pelvis heading, last frame against first).
// For a couple: the smallest distance between the two trunks (the segment Hips-Neck) and
// between any leg segments (UpLeg-Leg, Leg-Foot), between capsule axes; hip-to-hip distance
// (Hips joints, on the floor) median, 5th percentile, min, max; the fraction of frames where
// each dancer's pelvis faces the other within 60 degrees.
#pragma once

#include "duet/footplan.h"
#include "duet/motion.h"
#include "duet/song.h"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace duet::stepspace {

constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

struct DancerEvaluation {
    int steps = 0;  // planned steps measured
    double placement_mean_cm = kNotMeasured, placement_max_cm = kNotMeasured;
    double heading_error_mean_deg = kNotMeasured, heading_error_max_deg = kNotMeasured;
    int touchdowns_found = 0, touchdowns_within_frame = 0;
    double timing_mean_ms = kNotMeasured, timing_max_ms = kNotMeasured;
    std::vector<double> timing_ms;  // per planned step: touch-down found minus planned (NaN: missed)
    int stances = 0;
    double slide_mean_cm = kNotMeasured, slide_max_cm = kNotMeasured;
    double contact_to_beat_mean_ms = kNotMeasured;    // without a footplan, with a song
    double contact_to_beat_median_ms = kNotMeasured;
    double root_drift_cm = 0, root_wander_cm = 0, heading_drift_deg = 0;
    double frame_time = 0;
    // How far leg IK pulled each planted foot (leg_plant.h's PlantReport), when the synthesis
    // report is given (add_plant_report): a motion alone cannot tell.
    int plants = 0;
    double ik_correction_mean_cm = kNotMeasured, ik_correction_max_cm = kNotMeasured;
};

struct CoupleEvaluation {
    int frames = 0;
    double trunk_min_cm = kNotMeasured, legs_min_cm = kNotMeasured;
    double hip_median_cm = kNotMeasured, hip_p5_cm = kNotMeasured, hip_min_cm = kNotMeasured, hip_max_cm = kNotMeasured;
    double facing_fraction = kNotMeasured;
};

// `plan` and `song` may be null.
DancerEvaluation evaluate_dancer(const Motion& motion, const DancerFootplan* plan, const Song* song);
// Both motions sampled at the first one's frame times, over the shorter duration.
CoupleEvaluation evaluate_couple(const Motion& leader, const Motion& partner);
// The IK correction figures of a synthesis (plants, mean and max cm) into a dancer's figures.
void add_plant_report(DancerEvaluation& e, int plants, double mean_cm, double max_cm);
// The two dancers' figures together: counts added, means weighted by their counts, maxima.
DancerEvaluation combine(const DancerEvaluation& a, const DancerEvaluation& b);

// The smallest distance between segments [p0, p1] and [q0, q1].
double segment_distance(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& q0, const glm::dvec3& q1);

} // namespace duet::stepspace
