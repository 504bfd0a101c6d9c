// fuzz_audio: libFuzzer entry for the audio decoder (duet/audio_file.h, libsndfile behind it) and
// the beat tracker on what it decodes. Any bytes must give a song or a duet::Error: never a
// crash, a hang, an allocation the header asked for but the data cannot back, or a NaN beat.
// Link duet_audio_core (which brings duet_audio_file).
#include "audio_decode.h"
#include "audio_song.h"

#include "duet/audio_file.h"
#include "duet/error.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        duet::AudioFile file = duet::read_audio_bytes(std::string(reinterpret_cast<const char*>(data), size), "fuzz.wav",
                                                      /*mono=*/true);
        duet::audio::DecodedAudio audio;
        audio.mono = std::move(file.samples);
        audio.sample_rate = file.rate;
        audio.channels = file.file_channels;
        // The tracker's cost grows with the length; 20 s exercise every stage (tempo windows are 6 s).
        const size_t keep = size_t(20.0 * audio.sample_rate);
        if (audio.mono.size() > keep) audio.mono.resize(keep);
        duet::Song song = duet::track_audio_song(audio, "fuzz.wav");
        for (const auto& beat : song.beats)
            if (!std::isfinite(beat.time)) std::abort();  // a tracked beat must be a time
    } catch (const duet::Error&) {
        // bad input, reported: fine
    }
    return 0;
}
