// Decoding: formats libsndfile writes, mono mixing, and errors that name the file.
#include <doctest/doctest.h>

#include "audio_decode.h"
#include "audio_song.h"
#include "test_support.h"

#include <duet/audio_file.h>
#include <duet/error.h>

#include <sndfile.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>
#include <limits>

namespace {

// A stereo file whose frame i is (left(i), right(i)).
template <class Left, class Right>
void write_stereo(const std::string& path, int format, int rate, int frames, Left left, Right right) {
    SF_INFO info{};
    info.samplerate = rate;
    info.channels = 2;
    info.format = format;
    SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
    REQUIRE_MESSAGE(f != nullptr, "libsndfile cannot write ", path, ": ", sf_strerror(nullptr));
    std::vector<float> data(size_t(frames) * 2);
    for (int i = 0; i < frames; ++i) {
        data[size_t(2 * i)] = left(i);
        data[size_t(2 * i + 1)] = right(i);
    }
    sf_writef_float(f, data.data(), frames);
    sf_close(f);
}

// Left 0.5, right -0.25 constant, so the mono mix is 0.125.
void write_stereo(const std::string& path, int format, int rate, int frames) {
    write_stereo(path, format, rate, frames, [](int) { return 0.5f; }, [](int) { return -0.25f; });
}

// A 440 Hz tone, 0.5 left and 0.25 right in phase: the mono mix has RMS 0.375 / sqrt 2.
void write_tone(const std::string& path, int format, int rate, int frames) {
    auto tone = [rate](int i) { return float(std::sin(2 * 3.14159265358979 * 440.0 * i / rate)); };
    write_stereo(path, format, rate, frames, [&](int i) { return 0.5f * tone(i); }, [&](int i) { return 0.25f * tone(i); });
}

} // namespace

TEST_CASE("decode WAV and FLAC to mono") {
    const std::string dir = duet::test::temp_dir("audio-decode");
    struct Case { const char* name; int format; double tolerance; };
    for (Case c : {Case{"a.wav", SF_FORMAT_WAV | SF_FORMAT_PCM_16, 1e-3},
                   Case{"a.flac", SF_FORMAT_FLAC | SF_FORMAT_PCM_16, 1e-3}}) {
        const std::string path = dir + "/" + c.name;
        write_stereo(path, c.format, 22050, 4410);
        auto audio = duet::audio::decode_audio(path);
        CHECK(audio.channels == 2);
        CHECK(audio.sample_rate == 22050);
        REQUIRE(audio.mono.size() == 4410);
        CHECK(audio.duration() == doctest::Approx(0.2));
        CHECK(std::abs(audio.mono[100] - 0.125f) < c.tolerance);
    }
}

TEST_CASE("decode OGG and MP3 when this libsndfile has them") {
    const std::string dir = duet::test::temp_dir("audio-lossy");
    struct Case { const char* name; int format; };
    for (Case c : {Case{"a.ogg", SF_FORMAT_OGG | SF_FORMAT_VORBIS}, Case{"a.opus", SF_FORMAT_OGG | SF_FORMAT_OPUS},
                   Case{"a.mp3", SF_FORMAT_MPEG | SF_FORMAT_MPEG_LAYER_III}}) {
        SF_INFO info{};
        info.samplerate = 48000;
        info.channels = 2;
        info.format = c.format;
        if (!sf_format_check(&info)) {
            MESSAGE("skipped ", c.name, ": this libsndfile cannot write it");
            continue;
        }
        const std::string path = dir + "/" + c.name;
        write_tone(path, c.format, 48000, 48000);
        auto audio = duet::audio::decode_audio(path);
        CHECK(audio.sample_rate == 48000);
        // Lossy codecs pad and delay a little; the length and the level survive.
        REQUIRE(double(audio.mono.size()) == doctest::Approx(48000).epsilon(0.05));
        double sum2 = 0;
        for (size_t i = 12000; i < 36000; ++i) sum2 += double(audio.mono[i]) * audio.mono[i];
        CHECK_MESSAGE(std::sqrt(sum2 / 24000) == doctest::Approx(0.375 / std::sqrt(2.0)).epsilon(0.1), c.name);
    }
}

TEST_CASE("decode errors name the file and what was expected") {
    const std::string dir = duet::test::temp_dir("audio-bad");
    CHECK_THROWS_WITH_AS(duet::audio::decode_audio(dir + "/missing.wav"),
                         doctest::Contains("missing.wav: cannot decode audio"), duet::Error);
    const std::string junk = dir + "/junk.wav";
    std::ofstream(junk, std::ios::binary) << "RIFF\x10\x00\x00\x00WAVEfmt garbage";
    CHECK_THROWS_WITH_AS(duet::audio::decode_audio(junk), doctest::Contains("expected WAV, FLAC, OGG or MP3"),
                         duet::Error);
    // A truncated but valid header: the header claims more data than there is.
    const std::string cut = dir + "/cut.wav";
    write_stereo(cut, SF_FORMAT_WAV | SF_FORMAT_PCM_16, 44100, 1000);
    std::string bytes;
    { std::ifstream in(cut, std::ios::binary); bytes.assign(std::istreambuf_iterator<char>(in), {}); }
    bytes.resize(60);
    { std::ofstream out(cut, std::ios::binary | std::ios::trunc); out << bytes; }
    try {
        auto audio = duet::audio::decode_audio(cut);
        CHECK(audio.mono.size() <= 4);  // what little is there, never more
    } catch (const duet::Error& e) {
        CHECK(std::string(e.what()).find("cut.wav") != std::string::npos);
    }
}

TEST_CASE("audio options are validated with the field's name and range") {
    duet::AudioOptions o;
    CHECK_NOTHROW(o.validate());
    o.min_bpm = 230;
    CHECK_THROWS_WITH_AS(o.validate(), doctest::Contains("expected min_bpm < max_bpm"), duet::Error);
    o = {};
    o.beats_per_bar = 1;
    CHECK_THROWS_WITH_AS(o.validate(), doctest::Contains("beats_per_bar"), duet::Error);
    o = {};
    o.tightness = -1;
    CHECK_THROWS_WITH_AS(o.validate(), doctest::Contains("tightness"), duet::Error);
}

namespace {

std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

// A canonical 44-byte PCM WAV header; `data_bytes` is what it claims, not what follows.
std::string wav_header(int channels, int rate, uint32_t data_bytes) {
    auto u32 = [](uint32_t v) { return std::string{char(v), char(v >> 8), char(v >> 16), char(v >> 24)}; };
    auto u16 = [](uint16_t v) { return std::string{char(v), char(v >> 8)}; };
    const uint16_t block = uint16_t(channels * 2);
    return "RIFF" + u32(36 + data_bytes) + "WAVE" + "fmt " + u32(16) + u16(1) + u16(uint16_t(channels)) + u32(uint32_t(rate)) +
           u32(uint32_t(rate) * block) + u16(block) + u16(16) + "data" + u32(data_bytes);
}

} // namespace

TEST_CASE("decoding bytes in memory gives what decoding the file gives") {
    const std::string dir = duet::test::temp_dir("audio-bytes");
    const std::string path = dir + "/a.flac";
    write_tone(path, SF_FORMAT_FLAC | SF_FORMAT_PCM_16, 22050, 2205);
    const duet::AudioFile from_file = duet::read_audio_file(path, true);
    const duet::AudioFile from_bytes = duet::read_audio_bytes(read_bytes(path), "a.flac", true);
    CHECK(from_bytes.rate == 22050);
    CHECK(from_bytes.file_channels == 2);
    CHECK(from_bytes.samples == from_file.samples);
    CHECK_THROWS_WITH_AS(duet::read_audio_bytes("not audio at all", "junk.ogg"),
                         doctest::Contains("junk.ogg: cannot decode audio"), duet::Error);
}

TEST_CASE("a hostile header cannot make the decoder allocate what the data cannot back") {
    // Each header claims far more data than follows: the decoder gives what the bytes hold (or
    // a message naming the file), never reserves what the header asked for.
    struct Case { int channels; int rate; uint32_t claimed; };
    for (Case c : {Case{2, 8000, 0xfffffff0u}, Case{1, 48000, 1u << 30}, Case{1, 384000, 0x7fffffffu}}) {
        try {
            auto audio = duet::read_audio_bytes(wav_header(c.channels, c.rate, c.claimed) + std::string(200, '\x10'), "short.wav", true);
            CHECK(audio.samples.size() <= 100);
        } catch (const duet::Error& e) {
            CHECK(std::string(e.what()).find("short.wav") != std::string::npos);
        }
    }
    // More channels than a song has: a message, not a huge block buffer.
    CHECK_THROWS_WITH_AS(duet::read_audio_bytes(wav_header(1000, 8000, 2000 * 4) + std::string(2000 * 4, '\0'), "wide.wav"),
                         doctest::Contains("1000 channels at 8000 Hz (expected 1-64 channels"), duet::Error);
}

TEST_CASE("NaN and infinite samples in a float file decode as silence") {
    const std::string dir = duet::test::temp_dir("audio-nan");
    const std::string path = dir + "/nan.wav";
    SF_INFO info{};
    info.samplerate = 8000;
    info.channels = 1;
    info.format = SF_FORMAT_WAV | SF_FORMAT_FLOAT;
    SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
    REQUIRE(f != nullptr);
    const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
    std::vector<float> data = {0.5f, nan, -inf, inf, -0.25f};
    sf_writef_float(f, data.data(), sf_count_t(data.size()));
    sf_close(f);
    const duet::AudioFile audio = duet::read_audio_file(path);
    CHECK(audio.samples == std::vector<float>{0.5f, 0, 0, 0, -0.25f});
}
