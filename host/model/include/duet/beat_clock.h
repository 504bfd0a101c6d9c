// duet/beat_clock.h: how a beat becomes a time, and a time a beat — the one clock every plug-in
// uses (the footplans, the hand-IK spans, the viewer's HUD and footprints, the Lua API).
//
// Precedence, from a song and/or a danceplan:
//  1. the song's beat grid, when the song has one: it is the music. A whole beat inside the grid
//     is that beat's time exactly; anything else goes through Song::time_at_beat (between beats
//     through the tempo map, past the ends at the nearest tempo);
//  2. else a time written in the plan for that beat (a plan file's Time attribute);
//  3. else the plan's BeatsPerSecond, song beat 0 (the file's DanceBeat 1) at time 0;
//  4. else (neither) the song's tempo map, else 120 bpm.
// So a plan made for a song agrees with it everywhere, and a hand-written plan without times
// danced to a song with tempo changes follows the song's tempo.
//
// Beats here are 0-based song beat indices, fractional where needed (duet/song.h), as a plan's
// PlanBeat::song_beat is.
#pragma once

#include "duet/danceplan.h"
#include "duet/song.h"

#include <vector>

namespace duet {

class BeatClock {
public:
    // Either may be null; neither is copied, both must outlive the clock.
    explicit BeatClock(const Song* song = nullptr, const DancePlan* plan = nullptr);

    // Seconds of a fractional 0-based song beat.
    double time(double beat) const;
    // Seconds of a plan beat.
    double time(const PlanBeat& b) const { return time(double(b.song_beat)); }
    // The fractional 0-based beat at a time; the inverse of time().
    double beat_at(double seconds) const;
    // The tempo at a time, in (counted) beats per minute: 60 over the length of the beat there.
    double bpm_at(double seconds) const;

private:
    bool grid() const { return song_ && !song_->beats.empty(); }
    double plan_time(long beat) const;  // rules 2-4 for a whole beat

    const Song* song_;
    const DancePlan* plan_;
    std::vector<double> written_;  // per 0-based beat: the plan's own time, or NaN
};

} // namespace duet
