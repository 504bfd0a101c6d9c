// steady_song.h: a song made in memory — a steady tempo, a meter, no markers. For tests, the
// benchmark and danceplan.generate{song = {bpm = 180, beats = 400}} before a MIDI file exists.
#pragma once

#include "duet/song.h"

namespace duet::danceplan {

// `beats` beats at `bpm` beats per minute, in bars of `beats_per_bar`.
Song steady_song(double bpm, int beats, int beats_per_bar = 4);

} // namespace duet::danceplan
