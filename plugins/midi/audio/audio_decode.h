// audio_decode.h: an audio file (WAV, FLAC, OGG, MP3 where libsndfile has it) as mono samples.
#pragma once

#include <string>
#include <vector>

namespace duet::audio {

struct DecodedAudio {
    std::vector<float> mono;   // the channels averaged, full scale +-1
    double sample_rate = 0;    // samples per second
    int channels = 0;          // channels in the file
    double duration() const { return sample_rate > 0 ? double(mono.size()) / sample_rate : 0.0; }
};

// Decodes the whole file with libsndfile. Throws duet::Error naming the path and the reason
// (cannot open, unsupported format, no samples, absurd length, read error).
DecodedAudio decode_audio(const std::string& path);

} // namespace duet::audio
