// render.h: MIDI to audio with FluidSynth, for tests and benchmarks that need real audio.
#pragma once

#include <string>

namespace duet::test {

constexpr const char* soundfont_path = "/usr/share/sounds/sf2/FluidR3_GM.sf2";

// "" when fluidsynth and the GM soundfont are installed, else why not (for the skip message).
std::string fluidsynth_missing();

// Writes `midi_bytes` to dir/name.mid and renders dir/name.wav; returns the wav path.
// Throws std::runtime_error when fluidsynth fails.
std::string render_midi(const std::string& midi_bytes, const std::string& dir, const std::string& name);

// Renders an existing MIDI file to out_wav.
void render_midi_file(const std::string& midi_path, const std::string& out_wav);

} // namespace duet::test
