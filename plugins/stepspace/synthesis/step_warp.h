// step_warp.h: fitting an example step onto a planned one — the 2-D rigid alignment on the
// floor and the piecewise-linear time warp.
#pragma once

#include "duet/footplan.h"
#include "duet/motion.h"  // smoothstep

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <vector>

namespace duet::stepspace {

// A rigid motion of the floor: rotate by `yaw` about +Y through the origin, then translate.
struct Rigid2D {
    double yaw = 0;        // radians, counter-clockwise seen from above
    double tx = 0, tz = 0; // cm

    glm::dvec3 apply(const glm::dvec3& p) const;  // heights kept
    FootPlacement apply(const FootPlacement& p) const;
    glm::dquat rotation() const;                  // the rotation about +Y
};

// The weighted least-squares rigid motion taking points `from` onto `to` (x, z in .x, .y):
// yaw = atan2(sum w (qx pz - qz px), sum w (qx px + qz pz)) over centred points (Kovar's
// motion-graph closed form, in this project's yaw convention). Needs a positive total weight.
Rigid2D fit_rigid_2d(const std::vector<glm::dvec2>& from, const std::vector<glm::dvec2>& to, const std::vector<double>& weights);

// The alignment of an example step on a planned one. The support footprint counts fully (its
// position, and its heading through a point `kHeadingArm` cm ahead of it); f0 and f1 count with
// `fit_weight` each (0: the example's support lands exactly on the planned one).
Rigid2D align_step(const FootPlacement& ex_sup, const FootPlacement& ex_f0, const FootPlacement& ex_f1,
                   const FootPlacement& sup, const FootPlacement& f0, const FootPlacement& f1, double fit_weight);
constexpr double kHeadingArm = 20;

// The example time for plan time `t`. Both time lines are the step's four events: start,
// lift-off, touch-down, end (seconds, non-decreasing). Segments map linearly, so lift-off and
// touch-down land exactly on the planned times. A stance more than `max_stretch` times longer
// than the example's is not slowed down beyond that: the example holds its first (stance
// before) or last (stance after) frame for the excess. Outside [start, end] the ends are held.
double warp_time(const double plan[4], const double example[4], double t, double max_stretch);

} // namespace duet::stepspace
