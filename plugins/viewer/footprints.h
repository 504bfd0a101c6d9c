// footprints.h: where every planned step lands on the floor, for the viewer's floor and the chart.
//
// The footprints always come from a footplan, the model's one conversion of a danceplan
// (duet/footplan_convert.h: the neutral stance, the partner's distance, drift correction, the beat
// clock), so what the viewer draws is what the dancers dance.
#pragma once

#include "duet/danceplan.h"
#include "duet/footplan.h"
#include "duet/footplan_convert.h"
#include "duet/song.h"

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
    int song_beat = -1;     // 0-based song beat (labels show it + 1, the plan's DanceBeat); -1: the stance
    double time = 0;        // seconds of the touch-down (0 for the stance)
    std::string move;       // the move it belongs to ("" for the stance)
};

struct Footprints {
    std::vector<Footprint> stance;  // both dancers' feet before the first step (4 prints)
    std::vector<Footprint> steps;   // one per planned step that moves a foot, in time order
};

// Footprints from the stepspace plug-in's footplan: its touch-down placements, already absolute.
Footprints footprints_from_footplan(const Footplan& plan);

// Footprints of a plan alone: its footplan made with `options` on the song's clock (no song: the
// plan's own times), then footprints_from_footplan.
Footprints footprints_of(const DancePlan& plan, const Song* song = nullptr, const FootplanOptions& options = {});

} // namespace duet::viewer
