// song_builder.h: MIDI events -> duet::Song (tempo map, meters, beat grid, bars, sections).
//
// Tempo and time signature events come from every track, merged by tick; at equal ticks the
// later one (later track, later in its track) wins. No tempo means 120 bpm, no meter 4/4.
// Ticks become seconds segment by segment through the tempo map (SMPTE ticks have a fixed
// length). Beats are laid from each meter change on, in the chosen beat unit; bars restart at
// every meter change. Format 2 tracks are independent patterns, played one after another.
#pragma once

#include "duet/song.h"
#include "midi_reader.h"

#include <string>
#include <string_view>
#include <vector>

namespace duet::midi {

// What one beat is. Fixed: a note value in quarter notes (1 = quarter, 1.5 = dotted quarter).
// FollowMeter: the meter's denominator note, dotted in compound meters (6/8, 9/8, 12/8: a
// numerator divisible by 3 and above 3), as pretty_midi counts beats.
struct BeatUnit {
    enum Kind { Fixed, FollowMeter };
    Kind kind = Fixed;
    double quarters = 1.0;
};

// "quarter", "eighth", "half", "dotted-quarter", "dotted-eighth", "dotted-half", "meter".
BeatUnit beat_unit(std::string_view name);  // throws duet::Error listing the valid names
const std::vector<std::string>& beat_unit_names();

struct SongOptions {
    BeatUnit beat;
    size_t max_beats = size_t(4) << 20;  // a song longer than this is refused, not allocated
};

duet::Song build_song(const MidiFile& file, const SongOptions& options = {});

// read_midi_file(path) then build_song.
duet::Song load_song(const std::string& path, const SongOptions& options = {});

} // namespace duet::midi
