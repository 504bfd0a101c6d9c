// duet/audio_file.h: an audio file (WAV, FLAC, OGG, MP3 where libsndfile has it) as samples —
// the one decoder, for the midi plug-in's beat tracker (mono) and the viewer's player (all
// channels).
//
// Not part of libduet.so: it is the static library duet_audio_file (host/model/audio), linked by
// the plug-ins that decode audio, so that the host itself never loads libsndfile.
#pragma once

#include <string>
#include <vector>

namespace duet {

// Longer than any dance song; bounds memory for hostile or broken headers.
constexpr double kMaxAudioSeconds = 4 * 3600.0;

struct AudioFile {
    int rate = 0;                // frames per second
    int channels = 0;            // channels in `samples` (1 when mixed to mono)
    int file_channels = 0;       // channels in the file
    std::vector<float> samples;  // interleaved, full scale +-1
    long long frames() const { return channels > 0 ? (long long)(samples.size()) / channels : 0; }
    double duration() const { return rate > 0 ? double(frames()) / rate : 0.0; }
};

// Decodes the whole file, its channels averaged into one when `mono`. Throws duet::Error naming
// the path and the reason (cannot open, unsupported format, no samples, longer than
// kMaxAudioSeconds, read error). The path is noted as an input of the run (duet/files.h).
AudioFile read_audio_file(const std::string& path, bool mono = false);

} // namespace duet
