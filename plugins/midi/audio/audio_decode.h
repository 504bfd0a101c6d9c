// audio_decode.h: an audio file as the beat tracker reads it: mono samples (decoded by the
// model's one decoder, duet/audio_file.h).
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

// Decodes the whole file, its channels averaged (read_audio_file's errors).
DecodedAudio decode_audio(const std::string& path);

} // namespace duet::audio
