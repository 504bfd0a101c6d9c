// The one audio decoder (duet/audio_file.h): libsndfile in, float samples out.
#include "duet/audio_file.h"

#include "duet/error.h"
#include "duet/files.h"

#include <sndfile.h>

#include <memory>

namespace duet {

namespace {

struct SndfileCloser {
    void operator()(SNDFILE* file) const { sf_close(file); }
};

std::string hours(double seconds) { return std::to_string(int(seconds / 3600)) + " hours"; }

} // namespace

AudioFile read_audio_file(const std::string& path, bool mono) {
    SF_INFO info{};
    std::unique_ptr<SNDFILE, SndfileCloser> file(sf_open(path.c_str(), SFM_READ, &info));
    if (!file)
        throw Error(path + ": cannot decode audio: " + sf_strerror(nullptr) + " (expected WAV, FLAC, OGG or MP3)");
    note_input(path);
    if (info.channels < 1 || info.samplerate < 8000 || info.samplerate > 384000)
        throw Error(path + ": " + std::to_string(info.channels) + " channels at " + std::to_string(info.samplerate) +
                    " Hz (expected at least 1 channel at 8000-384000 Hz)");
    if (info.frames <= 0) throw Error(path + ": no audio samples (expected a non-empty song)");
    if (double(info.frames) / info.samplerate > kMaxAudioSeconds)
        throw Error(path + ": " + std::to_string(info.frames) + " frames at " + std::to_string(info.samplerate) +
                    " Hz is longer than " + hours(kMaxAudioSeconds) + " (expected a song)");

    AudioFile audio;
    audio.rate = info.samplerate;
    audio.file_channels = info.channels;
    audio.channels = mono ? 1 : info.channels;
    audio.samples.reserve(size_t(info.frames) * size_t(audio.channels));
    // Read in blocks: the header's frame count is a hint (MP3, OGG), the stream is the truth.
    const sf_count_t block_frames = 65536;
    std::vector<float> block(size_t(block_frames) * size_t(info.channels));
    for (;;) {
        const sf_count_t got = sf_readf_float(file.get(), block.data(), block_frames);
        if (got <= 0) break;
        if (!mono) {
            audio.samples.insert(audio.samples.end(), block.begin(), block.begin() + got * info.channels);
        } else {
            for (sf_count_t i = 0; i < got; ++i) {
                float sum = 0;
                for (int c = 0; c < info.channels; ++c) sum += block[size_t(i) * size_t(info.channels) + size_t(c)];
                audio.samples.push_back(sum / float(info.channels));
            }
        }
        if (audio.duration() > kMaxAudioSeconds)
            throw Error(path + ": audio longer than " + hours(kMaxAudioSeconds) + " (expected a song)");
    }
    if (sf_error(file.get()) != SF_ERR_NO_ERROR)
        throw Error(path + ": read error after " + std::to_string(audio.frames()) + " frames: " + sf_strerror(file.get()));
    if (audio.samples.empty()) throw Error(path + ": no audio samples could be decoded (expected a non-empty song)");
    return audio;
}

} // namespace duet
