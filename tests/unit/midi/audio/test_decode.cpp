// Decoding: formats libsndfile writes, mono mixing, and errors that name the file.
#include <doctest/doctest.h>

#include "audio_decode.h"
#include "audio_song.h"
#include "test_support.h"

#include <duet/error.h>

#include <sndfile.h>

#include <cmath>
#include <fstream>

namespace {

// A stereo file: left 0.5, right -0.25 constant, so the mono mix is 0.125.
void write_stereo(const std::string& path, int format, int rate, int frames) {
    SF_INFO info{};
    info.samplerate = rate;
    info.channels = 2;
    info.format = format;
    SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
    REQUIRE_MESSAGE(f != nullptr, "libsndfile cannot write ", path, ": ", sf_strerror(nullptr));
    std::vector<float> data(size_t(frames) * 2);
    for (int i = 0; i < frames; ++i) { data[size_t(2 * i)] = 0.5f; data[size_t(2 * i + 1)] = -0.25f; }
    sf_writef_float(f, data.data(), frames);
    sf_close(f);
}

// A stereo 440 Hz tone, 0.5 left and 0.25 right in phase: the mono mix has RMS 0.375 / sqrt 2.
void write_tone(const std::string& path, int format, int rate, int frames) {
    SF_INFO info{};
    info.samplerate = rate;
    info.channels = 2;
    info.format = format;
    SNDFILE* f = sf_open(path.c_str(), SFM_WRITE, &info);
    REQUIRE_MESSAGE(f != nullptr, "libsndfile cannot write ", path, ": ", sf_strerror(nullptr));
    std::vector<float> data(size_t(frames) * 2);
    for (int i = 0; i < frames; ++i) {
        float v = float(std::sin(2 * 3.14159265358979 * 440.0 * i / rate));
        data[size_t(2 * i)] = 0.5f * v;
        data[size_t(2 * i + 1)] = 0.25f * v;
    }
    sf_writef_float(f, data.data(), frames);
    sf_close(f);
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
