// audio_decode.cpp: the beat tracker's input, mono, from the one decoder (duet/audio_file.h).
#include "audio_decode.h"

#include "duet/audio_file.h"

namespace duet::audio {

DecodedAudio decode_audio(const std::string& path) {
    AudioFile file = read_audio_file(path, /*mono=*/true);
    DecodedAudio audio;
    audio.mono = std::move(file.samples);
    audio.sample_rate = file.rate;
    audio.channels = file.file_channels;
    return audio;
}

} // namespace duet::audio
