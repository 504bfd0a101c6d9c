// audio_song.h: a Song from an audio file (WAV, FLAC, OGG, MP3), by our own beat tracker.
//
// The pipeline: decode (libsndfile, mixed to mono) -> onset strength (log spectral flux) ->
// tempo over time (tempogram + dance prior + Viterbi) -> beats (Ellis dynamic programming)
// -> meter and downbeat guess -> Song.
//
// What the Song holds when it comes from audio:
// - source "audio", format 0, tracks 0, ppq 480; duration is the length of the audio.
// - beats: every tracked beat. Beat i has tick first_tick + 480*i, where first_tick is the time
//   of the first beat converted at the first tempo, so ticks count quarter notes from time 0.
// - tempo_map: the tempo changes the tracker followed. Entry 0 is at tick 0, time 0; further
//   entries sit on beats. Between entries the tempo is constant and predicts every beat's time
//   within AudioOptions::tempo_map_tolerance_s (a steady song gets one entry, a ramp many).
// - meters: one entry, 4/4 unless a waltz feel is detected (or beats_per_bar says so): 3/4.
// - bars: from the downbeat when the signal shows it (downbeats_known true); otherwise counted
//   from the first beat (downbeats_known false). Beats before the first downbeat form a short
//   first bar whose `beats` is how many it has, numbered as the last beats of a full bar.
#pragma once

#include <duet/song.h>

#include <string>

namespace duet {

struct AudioOptions {
    double min_bpm = 150;             // the dance's tempo range (salsa); the prior is flat inside
    double max_bpm = 220;
    int beats_per_bar = 0;            // 0: detect 3 or 4; 2..12: use this
    bool follow_tempo = true;         // follow tempo changes; false: one tempo for the song
    double tightness = 100;           // how strictly beats keep the period (Ellis' alpha)
    double tempo_window_s = 6.0;      // window of the local tempo estimate
    double tempo_change_cost = 8.0;   // cost of changing tempo, per octave (higher: steadier)
    double tempo_map_tolerance_s = 0.015;
    // Throws duet::Error naming the first bad field and its valid range.
    void validate() const;
};

// Decodes and tracks `path`. Throws duet::Error (naming the path) when it cannot be decoded.
Song load_audio_song(const std::string& path, const AudioOptions& options = {});

namespace audio { struct DecodedAudio; }
// The same, for samples already in memory (mono, any rate >= 8 kHz); `path` is only recorded.
Song track_audio_song(const audio::DecodedAudio& audio, const std::string& path,
                      const AudioOptions& options = {});

} // namespace duet
