// Turns under the arm (issue 16, item 5): when a dancer turns while a pair holds hands, the
// pair's contact rises above the turner's head and follows it round.
//
// The lift is a schedule per joined pair, known before any frame is solved: it rises ahead of
// the turn (the turning weight widened by a ramp either side) and is 0 wherever the pair is not
// fully held (narrowed by a ramp inside the hold), so the hand never rises or falls while the
// blend window takes or lets go of the hold (which would pop), and it changes at most by one
// ramp's worth a frame (kLiftRamp), eased by a smoothstep.
#pragma once

#include "duet/motion.h"

#include <glm/glm.hpp>

#include <vector>

namespace duet::ik {

// How much a dancer is turning at each frame, in [0, 1]: its hips' heading change over half a
// second around the frame, from 60 degrees (0) to 120 (1), smoothly.
std::vector<double> turn_weights(const Motion& m);

// The lift of one pair toward one turner, per frame, in [0, 1]: `turning` (turn_weights) where
// `held` (the pair's IK weight, per frame) is 1, within `ramp` seconds' rise and fall of both,
// and 0 for `settle` seconds after the hold is full and before it lets go (the arm settles from
// the lift before the blend window begins).
std::vector<double> turn_lift(const std::vector<double>& turning, const std::vector<double>& held, double frame_time,
                              double ramp, double settle);

// The contact point `contact` lifted toward `over` (the point above the turner's head) by
// `lift`: first up, then across, so that a hand rising from between the partners goes round
// the turner's face, not through it.
glm::dvec3 lifted_contact(const glm::dvec3& contact, const glm::dvec3& over, double lift);

// A critically damped follower (a spring of `omega` rad/s) of a wanted offset: held hands rise
// over a turner's head and go round it without the schedule's and the head's own
// accelerations (the head of a spinning dancer circles its axis). Not followed the frame
// before: it starts at the wanted offset (at rest), so a lift of 0 stays 0 exactly.
struct LiftFollower {
    double omega = 20;
    int frame = -10;
    glm::dvec3 x{0.0}, v{0.0};
    glm::dvec3 follow(const glm::dvec3& wanted, int f, double dt);
};

} // namespace duet::ik
