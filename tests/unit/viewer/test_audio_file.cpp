// Songs from audio files: decoding with libsndfile, and the live player's silent path.
#include <doctest/doctest.h>

#include "audio_file.h"

#include "duet/audio_file.h"
#include "test_support.h"

#include "duet/error.h"
#include "duet/files.h"

#include <sndfile.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

using namespace duet;
using namespace duet::viewer;

namespace {

// Writes interleaved samples to a WAV file of the given sample format (SF_FORMAT_FLOAT, _PCM_16...).
void write_wav(const std::string& path, int rate, int channels, int format, const std::vector<float>& samples) {
    SF_INFO info{};
    info.samplerate = rate;
    info.channels = channels;
    info.format = SF_FORMAT_WAV | format;
    SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
    REQUIRE_MESSAGE(f != nullptr, sf_strerror(nullptr));
    CHECK(sf_writef_float(f, samples.data(), sf_count_t(samples.size()) / channels) == sf_count_t(samples.size()) / channels);
    sf_close(f);
}

// A different value on every sample of both channels, so swapped or shifted samples show.
std::vector<float> stereo_tone(int frames) {
    std::vector<float> s;
    for (int i = 0; i < frames; ++i) {
        s.push_back(0.5f * float(std::sin(0.01 * i)));
        s.push_back(-0.25f * float(std::cos(0.003 * i)) + 0.001f * float(i % 7));
    }
    return s;
}

bool error_names(const std::string& path, const std::string& expected_file) {
    try {
        read_audio_file(path);
    } catch (const Error& e) {
        MESSAGE(std::string(e.what()));
        return std::string(e.what()).find(expected_file) != std::string::npos;
    }
    return false;
}

} // namespace

TEST_CASE("decode_audio_file returns the rate, channels and every sample of a WAV") {
    std::string dir = test::temp_dir("viewer-audio");
    // 70000 frames: more than one of the decoder's read blocks.
    std::vector<float> tone = stereo_tone(70000);
    write_wav(dir + "/float.wav", 22050, 2, SF_FORMAT_FLOAT, tone);
    AudioFile a = read_audio_file(dir + "/float.wav");
    CHECK(a.rate == 22050);
    CHECK(a.channels == 2);
    CHECK(a.frames() == 70000);
    REQUIRE(a.samples.size() == tone.size());
    size_t mismatches = 0;
    for (size_t i = 0; i < tone.size(); ++i) mismatches += a.samples[i] != tone[i];
    CHECK(mismatches == 0);  // 32-bit float WAV is lossless

    // 16-bit PCM mono comes back at full scale +-1. libsndfile writes floats scaled by 32767 and
    // reads them back divided by 32768, so allow two quantisation steps, not one.
    std::vector<float> mono;
    for (int i = 0; i < 1000; ++i) mono.push_back(0.9f * float(std::sin(0.05 * i)));
    write_wav(dir + "/pcm16.wav", 8000, 1, SF_FORMAT_PCM_16, mono);
    AudioFile b = read_audio_file(dir + "/pcm16.wav");
    CHECK(b.rate == 8000);
    CHECK(b.channels == 1);
    REQUIRE(b.samples.size() == mono.size());
    double worst = 0;
    for (size_t i = 0; i < mono.size(); ++i) worst = std::max(worst, double(std::abs(b.samples[i] - mono[i])));
    CHECK(worst <= 2.0 / 32768);
    std::filesystem::remove_all(dir);
}

TEST_CASE("an unreadable audio file is a duet::Error naming the file") {
    std::string dir = test::temp_dir("viewer-audio-bad");
    CHECK(error_names(dir + "/missing.wav", "missing.wav"));
    write_file_atomic(dir + "/garbage.wav", std::string("RIFF this is not a wave file at all"));
    CHECK(error_names(dir + "/garbage.wav", "garbage.wav"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("the audio file player reports why it is silent and then ignores play requests") {
    std::string dir = test::temp_dir("viewer-audio-player");
    AudioFilePlayer broken(dir + "/missing.wav");
    CHECK_FALSE(broken.audible());
    CHECK(broken.status().find("missing.wav") != std::string::npos);
    CHECK(broken.status().find("silent") != std::string::npos);
    broken.play_from(3.0, 1.0);
    CHECK(broken.seconds() == 0.0);

    write_wav(dir + "/tone.wav", 44100, 2, SF_FORMAT_FLOAT, stereo_tone(4410));
    AudioFilePlayer player(dir + "/tone.wav");
    MESSAGE(player.status());
    if (player.audible()) {
        CHECK(player.status().find("tone.wav") != std::string::npos);
        player.play_from(0.05, 1.0);
        CHECK(player.seconds() >= 0.05);
        player.pause();
    } else {
        // No sound device (the usual case on build machines): silent, with the reason given.
        CHECK(player.status().find("no audio device") != std::string::npos);
        player.play_from(0.05, 1.0);
        CHECK(player.seconds() == 0.0);
    }
    std::filesystem::remove_all(dir);
}
