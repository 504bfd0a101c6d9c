// leg_plant.h: the spatial warp after blending — feet onto the footplan, legs by two-bone IK.
//
// Per foot, a target: while the footplan has the foot planted, the whole foot is held still —
// the ankle exactly over its footprint, the foot's orientation the motion's own at mid-stance
// turned to the footprint's heading, and so low that its lowest point (ankle or toe) rests on
// the ground (a low percentile of the motion's foot heights, as footstep detection estimates
// the floor). From mid-stance to the lift-off the held foot keeps the motion's heel rise: it
// pitches about its ball (the toe joint, which stays put) as far as the motion's ankle-to-ball
// line pitches down beyond its mid-stance pitch, so the example's heel-toe roll survives the
// plant. During a swing, the motion's own swing plus a correction that goes smoothly
// (smoothstep) from the lift-off error (the held pose before minus the motion's foot at
// lift-off) to the touch-down error (the held pose after minus the motion's foot at touch-
// down): position offsets blend linearly, orientation offsets by slerp. So the path is
// continuous, lands exactly on f1 at the touch-down time, and no contact point slides or dips
// through the floor while planted.
// A swing whose foot would stay lower than `min_clearance` above the ground (a step in place
// whose example barely lifts the foot) gets a bump over the swing (27/4 u (1 - u)², u from 0
// to 1), so the foot visibly leaves the floor and comes down onto it at rest, on the beat.
// A pivot stance (the stance after a step duet::pivot_steps marks: part of a spin or a half
// turn) is danced on the ball of the foot. The foot turns part of the step's turn in the air
// and lands pivot_floor_turn short of f1's heading, with the heel up kPivotHeelRise (or the
// motion's rise, if more) and its ball (the toe joint) on pivot_ball; over the stance (at most
// kPivotMaxTime) it turns, smoothstep in time, about the vertical through its still ball to
// f1's heading. So the dancer spins on the ball instead of snapping the flat foot to f1 at
// touch-down; the swings in and out follow (they end and start on the held pose), and the
// root does not follow the heel's swing round the ball. The ball is that of a flat foot on
// f1's ankle point at the middle of the floor turn, so the ankle swings round f1 (up to
// 2 L sin(turn / 4) off it, L the ball's reach). Half the turn on the floor: the whole of it
// (the heel swinging 2 L sin(turn / 2) round a ball ahead of f1) took the dile que no's legs
// to 6.4 cm apart (a leg through the other's; 10.4 at a half, 9.3 before the pivots).
// The root is shifted by the mean of the two feet's horizontal corrections (half a swing
// correction while the support foot needs none), and lowered where a leg would otherwise not
// reach (a running maximum of the needed drop, then smoothed, so it never pops). Then each leg
// is solved with the model's two-bone solve and aim (duet/two_bone.h, which ik.solve_leg uses
// too) — thigh and shin aimed at the solved knee and ankle, the knee bending in its original
// plane, the foot given its target orientation.
#pragma once

#include "duet/footplan.h"
#include "duet/motion.h"

namespace duet::stepspace {

struct PlantReport {
    double max_miss = 0;     // cm: the largest distance between a solved ankle and its target
    double max_drop = 0;     // cm: the most the root was lowered for reach
    // How far leg IK had to move each planted foot: per plant (a foot held still between a
    // touch-down and its next lift-off), the largest distance over its frames between the
    // blended motion's ankle and the held one (rolled with the heel rise); the mean and the largest over all plants. A
    // placement of 0.000 cm says the IK hit its target, this says how far it had to pull.
    int plants = 0;
    double correction_mean_cm = 0, correction_max_cm = 0;
};

struct PlantOptions {
    double min_clearance = 4;  // cm the lowest point of a swinging foot rises at least
};

constexpr double kPivotHeelRise = 20 * M_PI / 180;  // radians the heel is up about the ball
constexpr double kPivotMaxTime = 0.8;                // s: a pivot's turn takes at most this
constexpr double kPivotFloorShare = 0.5;             // of the step's turn danced on the ball

// The horizontal distance from ankle to ball: the toe joint's offset (or the ankle's end site)
// on the floor, as the skeleton has it.
double ball_reach(const glm::dvec3& toe_offset);
// The turn a pivot step's foot makes on its ball (radians, the rest it makes in the air).
double pivot_floor_turn(const Footstep& step);
// Where a pivot stance holds the ball, on the floor (x, z): the ball of a flat foot on f1's
// ankle point half way through the floor turn `turn` (so the heel swings round f1, not off it).
glm::dvec2 pivot_ball(const FootPlacement& f1, double turn, double reach);

// Rewrites the root positions and the leg joints' rotations of `motion` in place.
PlantReport plant_feet(Motion& motion, const DancerFootplan& plan, const PlantOptions& options = {});

} // namespace duet::stepspace
