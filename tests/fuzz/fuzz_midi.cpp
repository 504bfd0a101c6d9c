// fuzz_midi: libFuzzer entry for the MIDI reader and song builder. Any input must give a
// song or a duet::Error: never a crash, a hang, or a read past the buffer (build with
// -fsanitize=fuzzer,address,undefined and link duet_midi_core).
#include "song_builder.h"

#include "duet/error.h"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    duet::midi::ReadLimits limits;
    limits.max_events = size_t(1) << 20;  // keep each run small
    duet::midi::SongOptions options;
    options.max_beats = size_t(1) << 16;
    try {
        auto file = duet::midi::read_midi(std::string(reinterpret_cast<const char*>(data), size), "fuzz.mid", limits);
        duet::Song song = duet::midi::build_song(file, options);
        if (!song.beats.empty()) (void)song.beat_at(song.time_at_beat(double(song.beats.size()) / 2));
    } catch (const duet::Error&) {
        // bad input, reported: fine
    }
    return 0;
}
