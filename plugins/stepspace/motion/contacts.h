// contacts.h: footstep detection — when and where each foot is planted on the floor.
//
// Per foot: the lower of ankle and toe must be near the floor and its horizontal speed low.
// The thresholds are chosen from the clip itself (thesis 5.4 tuned them by hand per move):
// the floor is a low percentile of foot heights; height and speed thresholds split the two
// modes (planted / swinging) of their distributions (Otsu's criterion), clamped to plausible
// ranges. Hysteresis (looser thresholds to stay planted than to become planted), bridging of
// 1-2 frame gaps in which the foot stays low, and a minimum contact length clean up noise.
#pragma once

#include "duet/footplan.h"
#include "duet/motion.h"

#include <vector>

namespace duet::stepspace {

// The joints that carry one foot: ankle (LeftFoot), toe (LeftToeBase) and thigh (LeftUpLeg).
struct FootJoints {
    int hip = -1, knee = -1, ankle = -1, toe = -1;
};
// Found by role (duet/joints.h: CMU LeftUpLeg, LeftLeg, LeftFoot, LeftToeBase, or an alias);
// throws duet::Error naming the joint it could not find and the skeleton's closest name.
FootJoints find_foot_joints(const Skeleton& skeleton, Foot foot);

struct Contact {
    Foot foot = Foot::Left;
    int first = 0, last = 0;    // frames, inclusive
    glm::dvec3 position{0.0};   // the planted ankle, projected on the floor (y = floor), world cm
    double yaw = 0;             // the foot's heading (ankle -> toe) in radians (duet/motion.h)
    int frames() const { return last - first + 1; }
};

struct ContactOptions {
    double min_duration = 0.05;   // seconds; at least 3 frames at 60 fps
    double bridge = 0.034;        // seconds; gaps up to this long (2 frames at 60 fps) are closed
    double hysteresis = 1.5;      // stay-planted thresholds = this x the become-planted ones
    // Set to override the automatic choice (cm above the floor, cm/s); <= 0 means automatic.
    double height_threshold = 0;
    double speed_threshold = 0;
};

// What detection chose for one foot, for reports and tests.
struct FootThresholds {
    double floor = 0;    // world height of the floor (cm)
    double height = 0;   // cm above the floor
    double speed = 0;    // cm/s
};

struct ContactResult {
    std::vector<Contact> contacts;       // both feet, ordered by first frame, then foot
    FootThresholds thresholds[2];        // [left, right]
};

// Detects the contacts of both feet. A T-pose first frame (Motion::tpose_first_frame) is ignored.
ContactResult detect_contacts(const Motion& motion, const ContactOptions& options = {});

// Per frame world heights (lower of ankle and toe) and horizontal speeds of one foot.
struct FootTrack {
    std::vector<double> height;  // cm
    std::vector<double> speed;   // cm/s
    std::vector<glm::dvec3> ankle, toe;
};
FootTrack foot_track(const Motion& motion, const FootJoints& joints);

// The threshold that best splits `values` into two groups (Otsu), searched in [lo, hi].
double two_mode_threshold(const std::vector<double>& values, double lo, double hi);

} // namespace duet::stepspace
