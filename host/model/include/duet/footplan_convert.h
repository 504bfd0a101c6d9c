// footplan_convert.h: a danceplan and a song become one footplan per dancer (thesis 4.2).
//
// Both dancers start in a neutral stance: feet `stance_width` apart, side by side, the leader
// centred on the origin facing +X, the partner centred at (distance, 0) facing the leader (-X).
// Each planned step is relative to the support foot (docs/formats.md): the support foot is where the
// other foot stands, f1 = the support placement composed with (X, Z, Rot), f0 = where the active
// foot stood. A null step (Foot 2) adds nothing: both feet stay planted. Steps by the same foot
// in a row all use the other foot as support, which therefore has one long stance.
//
// Times come from the beat clock (duet/beat_clock.h: the song's grid first, else the plan's own
// times): the touch-down is on the step's beat; the lift-off is
// `stance_ratio` of the way from the previous beat to it (0.5: half the beat in double support,
// half in the air). A step starts at the dancer's previous touch-down (time 0 for the first)
// and ends at the dancer's next lift-off (the end of the plan for the last).
//
// Drift: salsa moves are "perfect steps" that bring both feet back to where the move began.
// A move whose footprints do not (TurnRight's two -179 degree turns end 2 degrees off) is
// reported, and unless told otherwise its drift is taken out, spread over the move's steps of
// each foot (each foot's k-th of n placements gets k/n of the correction), so both feet end the
// move exactly where it began and the two dancers keep their planned relative placement.
// A move that ends turned by a half turn (within `travel_degrees` of 180) is a place change on
// purpose: the cross-body lead turns both dancers 180 degrees and puts each in the other's place.
// Its footprints are kept as written, and it is no drift. (danceplan.lint warns when the partner
// move danced with it does not change places too.)
#pragma once

#include "duet/danceplan.h"
#include "duet/footplan.h"
#include "duet/song.h"

#include <string>
#include <vector>

namespace duet {

// Where the partners start: this far apart (cm, stance centre to stance centre, hip to hip),
// each with the feet this far apart. The one place these numbers are written.
constexpr double kPartnerDistance = 70;
constexpr double kStanceWidth = 20;

struct FootplanOptions {
    double distance = kPartnerDistance;  // cm between the two dancers' stance centres (hip to hip)
    double stance_ratio = 0.5;   // fraction of the beat before a touch-down with both feet down, (0, 1)
    double stance_width = kStanceWidth;  // cm between a dancer's feet in the neutral stance
    bool correct_drift = true;   // take each move's drift out (see above)
    double drift_cm = 0.5;       // a move drifts when a foot ends farther than this from its start
    double drift_degrees = 0.5;  // ... or turned by more than this
    double travel_degrees = 10;  // a move ending this close to a half turn changes places: kept as written
};

// A move (one run of plan beats of one ParentMove) whose footprints did not return.
struct MoveDrift {
    std::string dancer;      // "leader" or "partner"
    std::string move;
    int first_song_beat = 0; // 0-based song beats the move spans (Lua and messages add 1)
    int last_song_beat = 0;
    double distance = 0;     // cm: the larger of the two feet's end-to-start distances
    double degrees = 0;      // the larger of the two feet's heading changes (absolute)
    bool corrected = false;  // taken out of the footplan
};

struct FootplanResult {
    Footplan footplan;
    std::vector<MoveDrift> drifts;
};

// The neutral stance of a dancer centred at (x, z) facing `yaw` (radians): left, right.
void neutral_stance(double x, double z, double yaw, double width, FootPlacement& left, FootPlacement& right);

// Converts the plan. Throws duet::Error for bad options, or a plan beat beyond what the song and
// the plan's own times can place.
FootplanResult make_footplans(const DancePlan& plan, const Song& song, const FootplanOptions& options = {});

} // namespace duet
