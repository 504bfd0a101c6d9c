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
// lift-off, touch-down, end (seconds, non-decreasing); lift-off and touch-down land exactly on
// the planned times. Between the events the map is a monotone cubic (Fritsch-Carlson, PCHIP
// slopes), so the example's playback rate changes smoothly: a piecewise-linear map would jump
// in rate at lift-off and touch-down, and every joint's velocity with it (the acceleration
// spikes issue 15 measured at plants and lifts). At a touch-down the rate is the harmonic mean
// of the swing's and the stance's, so a swing squeezed into a short plan slows down before it
// lands instead of hitting the floor at the squeezed speed. A stance more than `max_stretch`
// times longer than the example's is not slowed down beyond that: the example holds its first
// (stance before) or last (stance after) frame for the excess. A stance more than `max_squeeze`
// times shorter than the example's is not sped up beyond that either: the example's stance is
// trimmed at its far end (the start of its stance before, the end of its stance after), because
// squeezing time by r multiplies every acceleration by r² (the CMU stances, played into a
// plan's half-beat double support at 3x, lurched at 8x their real acceleration). Outside
// [start, end] the ends are held (`at`) or continued at the end rates (`extrapolated`, for
// inertialized blending).
class TimeWarp {
public:
    TimeWarp() = default;
    TimeWarp(const double plan[4], const double example[4], double max_stretch, double max_squeeze = 1e9);
    double at(double t) const;
    double extrapolated(double t) const;
    double rate(double t) const;  // d(example time)/d(plan time)

private:
    std::vector<double> p_, e_, m_;  // knots (plan, example times) and slopes
};

// TimeWarp(plan, example, max_stretch).at(t).
double warp_time(const double plan[4], const double example[4], double t, double max_stretch);

} // namespace duet::stepspace
