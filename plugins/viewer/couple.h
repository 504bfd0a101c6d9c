// couple.h: everything the viewer shows — two motions, the plan, the song and the footprints.
#pragma once

#include "footprints.h"

#include "duet/beat_clock.h"
#include "duet/body_mesh.h"
#include "duet/danceplan.h"
#include "duet/motion.h"
#include "duet/song.h"

#include <memory>
#include <vector>

namespace duet::viewer {

struct Couple {
    std::shared_ptr<const Motion> leader;   // may be null: that dancer is not drawn
    std::shared_ptr<const Motion> partner;
    std::shared_ptr<const DancePlan> plan;  // may be null: no footprints, no moves in the HUD
    std::shared_ptr<const Song> song;       // may be null: beats from the plan's tempo
    Footprints prints;                      // filled by finish()
    BeatClock clock;                        // the song's and plan's clock (duet/beat_clock.h), by finish()
    // The bodies drawn on the motions' skeletons (duet/body_mesh.h), by finish(); null without a motion.
    std::shared_ptr<const BodyMesh> leader_body, partner_body;

    // Sets the clock, the footprints (from `footplan` when given, else from the plan) and the
    // bodies. Call again whenever song, plan or motions change.
    void finish(const Footplan* footplan = nullptr);
    // The length of the show: the song's, else the longest motion's, else the plan's.
    double duration() const;
    // Seconds of a 0-based song beat.
    double beat_time(int song_beat) const { return clock.time(double(song_beat)); }
    // The tempo at time t in beats per minute.
    double bpm_at(double t) const { return clock.bpm_at(t); }
};

} // namespace duet::viewer
