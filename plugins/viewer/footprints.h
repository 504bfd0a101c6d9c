// footprints.h: where every planned step lands on the floor, for the viewer's floor and the chart.
//
// A danceplan's steps are relative (FORMATS.md): each lands relative to the support foot, in the
// support foot's frame. The viewer accumulates them from a neutral stance, leader at the origin
// facing +X, partner 70 cm in front facing the leader. This is a small local copy for display;
// the stepspace plug-in owns the authoritative conversion (with timing) into a duet::Footplan,
// and when one is given the viewer draws its placements instead.
#pragma once

#include "duet/danceplan.h"
#include "duet/footplan.h"

#include <string>
#include <vector>

namespace duet::viewer {

enum class Dancer : int { Leader = 0, Partner = 1 };

inline const char* dancer_name(Dancer d) { return d == Dancer::Leader ? "leader" : "partner"; }

// One footprint on the floor (world: cm, yaw radians as duet/motion.h).
struct Footprint {
    Dancer dancer = Dancer::Leader;
    Foot foot = Foot::Left;
    double x = 0, z = 0, yaw = 0;
    int beat = 0;           // the plan's 1-based DanceBeat; 0 for the starting stance
    double time = 0;        // seconds of the touch-down (0 for the stance)
    std::string move;       // the move it belongs to ("" for the stance)
    int move_beat = 0;
};

struct Footprints {
    std::vector<Footprint> stance;  // both dancers' feet before the first step (4 prints)
    std::vector<Footprint> steps;   // one per planned step that moves a foot, in beat order
};

constexpr double kPartnerDistance = 70.0;  // cm between the two dancers' starting positions
constexpr double kStanceHalfWidth = 10.0;  // cm from a dancer's centre line to each foot

// Footprints of a plan, accumulated from the neutral stance. `beat_time` maps a PlanBeat to its
// time (the song's beat grid when there is one, else plan.time_of).
Footprints footprints_from_plan(const DancePlan& plan);
Footprints footprints_from_plan(const DancePlan& plan, const std::vector<double>& beat_times);

// Footprints from the stepspace plug-in's footplan: its touch-down placements, already absolute.
Footprints footprints_from_footplan(const Footplan& plan);

// The world position of a point given in a foot's frame (+x forward, +z right).
void place_in_foot_frame(double sup_x, double sup_z, double sup_yaw, double x, double z, double& out_x, double& out_z);

} // namespace duet::viewer
