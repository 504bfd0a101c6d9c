// The one audio decoder (duet/audio_file.h): libsndfile in, float samples out.
#include "duet/audio_file.h"

#include "duet/error.h"
#include "duet/files.h"

#include <sndfile.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

namespace duet {

namespace {

struct SndfileCloser {
    void operator()(SNDFILE* file) const { sf_close(file); }
};

std::string hours(double seconds) { return std::to_string(int(seconds / 3600)) + " hours"; }

} // namespace

namespace {

// A file's bytes as libsndfile's virtual I/O reads them (read_audio_bytes).
struct MemoryStream {
    const std::string* bytes;
    sf_count_t at = 0;
};

sf_count_t memory_length(void* user) { return sf_count_t(static_cast<MemoryStream*>(user)->bytes->size()); }

sf_count_t memory_seek(sf_count_t offset, int whence, void* user) {
    auto* m = static_cast<MemoryStream*>(user);
    const sf_count_t size = sf_count_t(m->bytes->size());
    sf_count_t to = whence == SEEK_SET ? offset : whence == SEEK_CUR ? m->at + offset : size + offset;
    if (to < 0 || to > size) return -1;
    return m->at = to;
}

sf_count_t memory_read(void* out, sf_count_t count, void* user) {
    auto* m = static_cast<MemoryStream*>(user);
    const sf_count_t left = sf_count_t(m->bytes->size()) - m->at;
    const sf_count_t n = count < left ? count : left;
    if (n <= 0) return 0;
    std::memcpy(out, m->bytes->data() + m->at, size_t(n));
    m->at += n;
    return n;
}

sf_count_t memory_write(const void*, sf_count_t, void*) { return 0; }

sf_count_t memory_tell(void* user) { return static_cast<MemoryStream*>(user)->at; }

// More channels than any song has; bounds the block buffer for hostile headers.
constexpr int kMaxChannels = 64;
// The header's frame count is only trusted this far for reserving memory (a hostile header may
// claim hours of audio in a few bytes); the vector grows past it when the stream really is longer.
constexpr double kReserveSeconds = 600;

AudioFile decode(SNDFILE* file, const SF_INFO& info, const std::string& name, bool mono) {
    if (info.channels < 1 || info.channels > kMaxChannels || info.samplerate < 8000 || info.samplerate > 384000)
        throw Error(name + ": " + std::to_string(info.channels) + " channels at " + std::to_string(info.samplerate) +
                    " Hz (expected 1-" + std::to_string(kMaxChannels) + " channels at 8000-384000 Hz)");
    if (info.frames <= 0) throw Error(name + ": no audio samples (expected a non-empty song)");
    if (double(info.frames) / info.samplerate > kMaxAudioSeconds)
        throw Error(name + ": " + std::to_string(info.frames) + " frames at " + std::to_string(info.samplerate) +
                    " Hz is longer than " + hours(kMaxAudioSeconds) + " (expected a song)");

    AudioFile audio;
    audio.rate = info.samplerate;
    audio.file_channels = info.channels;
    audio.channels = mono ? 1 : info.channels;
    const double reserve_frames = std::min(double(info.frames), kReserveSeconds * info.samplerate);
    audio.samples.reserve(size_t(reserve_frames) * size_t(audio.channels));
    // Read in blocks: the header's frame count is a hint (MP3, OGG), the stream is the truth.
    const sf_count_t block_frames = 65536;
    std::vector<float> block(size_t(block_frames) * size_t(info.channels));
    for (;;) {
        const sf_count_t got = sf_readf_float(file, block.data(), block_frames);
        if (got <= 0) break;
        // A float file may hold NaN or infinite samples: silence, so that no NaN reaches the
        // tracker's sums or the speakers.
        for (sf_count_t i = 0; i < got * info.channels; ++i)
            if (!std::isfinite(block[size_t(i)])) block[size_t(i)] = 0;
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
            throw Error(name + ": audio longer than " + hours(kMaxAudioSeconds) + " (expected a song)");
    }
    if (sf_error(file) != SF_ERR_NO_ERROR)
        throw Error(name + ": read error after " + std::to_string(audio.frames()) + " frames: " + sf_strerror(file));
    if (audio.samples.empty()) throw Error(name + ": no audio samples could be decoded (expected a non-empty song)");
    return audio;
}

const char* kExpected = " (expected WAV, FLAC, OGG or MP3)";

} // namespace

AudioFile read_audio_file(const std::string& path, bool mono) {
    SF_INFO info{};
    std::unique_ptr<SNDFILE, SndfileCloser> file(sf_open(path.c_str(), SFM_READ, &info));
    if (!file) throw Error(path + ": cannot decode audio: " + sf_strerror(nullptr) + kExpected);
    note_input(path);
    return decode(file.get(), info, path, mono);
}

AudioFile read_audio_bytes(const std::string& bytes, const std::string& name, bool mono) {
    SF_VIRTUAL_IO io{memory_length, memory_seek, memory_read, memory_write, memory_tell};
    MemoryStream stream{&bytes};
    SF_INFO info{};
    std::unique_ptr<SNDFILE, SndfileCloser> file(sf_open_virtual(&io, SFM_READ, &info, &stream));
    if (!file) throw Error(name + ": cannot decode audio: " + sf_strerror(nullptr) + kExpected);
    return decode(file.get(), info, name, mono);
}

} // namespace duet
