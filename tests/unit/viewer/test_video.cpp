// Frames and video: duration x fps PNG frames; ffprobe finds one video and one audio stream,
// both of the song's length; the same inputs give the same bytes.
#include <doctest/doctest.h>

#include "audio.h"
#include "encoder.h"
#include "mannequin.h"
#include "gl_support.h"
#include "plans.h"
#include "test_support.h"

#include "duet/files.h"

#include <filesystem>
#include <fstream>
#include <sstream>

using namespace duet;
using namespace duet::viewer;
using namespace duet::viewer::gltest;
namespace fs = std::filesystem;

namespace {

// A 2-second format 0 MIDI file at 120 bpm: three piano notes of 0.5, 0.5 and 1 s.
std::string two_second_midi() {
    const unsigned char track[] = {
        0x00, 0xFF, 0x51, 0x03, 0x07, 0xA1, 0x20,  // tempo 500000 us per quarter
        0x00, 0xC0, 0x00,                          // piano
        0x00, 0x90, 0x3C, 0x64, 0x83, 0x60, 0x80, 0x3C, 0x00,
        0x00, 0x90, 0x40, 0x64, 0x83, 0x60, 0x80, 0x40, 0x00,
        0x00, 0x90, 0x43, 0x64, 0x87, 0x40, 0x80, 0x43, 0x00,
        0x00, 0xFF, 0x2F, 0x00};
    std::string s = std::string("MThd\0\0\0\6\0\0\0\1\x01\xE0", 14) + "MTrk";
    uint32_t n = sizeof track;
    s += char(n >> 24), s += char(n >> 16), s += char(n >> 8), s += char(n);
    s.append(reinterpret_cast<const char*>(track), sizeof track);
    return s;
}

// The bytes of an output (read_file would mark it as an input, and render refuses to overwrite those).
std::string bytes_of(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
}

std::vector<std::string> lines(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
        if (!l.empty()) out.push_back(l);
    return out;
}

} // namespace

TEST_CASE("render writes duration x fps numbered PNG frames of the asked size") {
    require_context();
    Couple c = still_couple();
    RenderOptions o;
    o.width = 160;
    o.height = 96;
    o.fps = 12;
    o.to = 1.5;
    o.samples = 0;
    o.frames = duet::test::temp_dir("viewer-frames") + "/frames";
    RenderResult r = render(c, o);
    CHECK(r.frames == 18);
    int files = 0;
    for (const auto& e : fs::directory_iterator(o.frames)) files += e.path().extension() == ".png";
    CHECK(files == 18);
    Image last = decode_png(read_file(o.frames + "/frame_000018.png"), "frame_000018.png");
    CHECK(last.width == 160);
    CHECK(last.height == 96);
    CHECK(!fs::exists(o.frames + "/frame_000019.png"));
    CHECK(frame_count(90.0, 30) == 2700);
}

TEST_CASE("the overlapped pipeline writes the very frames a one-at-a-time snapshot draws") {
    // render() reads frames back through pixel buffers while the next is drawn and writes them on
    // another thread; snapshot() draws, reads and flips one frame with nothing in flight. Both
    // must give the same pixels, frame after frame, in order, for moving dancers.
    require_context();
    Couple c;
    c.leader = std::make_shared<Motion>(mannequin_motion(0, 0, 0, 2, 60, 1));
    c.partner = std::make_shared<Motion>(mannequin_motion(kPartnerDistance, 0, 3.14159265, 2, 60, 1));
    c.finish();
    RenderOptions o;
    o.width = 192;
    o.height = 108;
    o.fps = 10;
    o.to = 1.3;
    o.frames = duet::test::temp_dir("viewer-overlap") + "/frames";
    RenderResult r = render(c, o);
    REQUIRE(r.frames == 13);
    for (int i = 0; i < r.frames; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "/frame_%06d.png", i + 1);
        INFO("frame " << i + 1);
        Image drawn = decode_png(read_file(o.frames + name), name);
        Image alone = snapshot(c, o.from + i / o.fps, o);
        CHECK(drawn.rgba == alone.rgba);
    }
}

TEST_CASE("the video holds one video and one audio stream, both of the song's length" * doctest::test_suite("needs_ffmpeg")) {
    require_context();
    if (run_program("ffprobe", {"-version"}) != 0 || run_program("ffmpeg", {"-version"}) != 0)
        duet::test::skip("ffmpeg/ffprobe not installed (Debian's ffmpeg)");
    if (default_soundfont().empty()) duet::test::skip("no soundfont (Debian's fluid-soundfont-gm)");
    std::string dir = duet::test::temp_dir("viewer-video");
    auto song = std::make_shared<Song>(plans::steady_song(4, 120));
    song->path = dir + "/song.mid";
    song->duration = 2.0;
    write_file_atomic(song->path, two_second_midi());
    Couple c = still_couple();
    c.song = song;
    c.plan = std::make_shared<DancePlan>(plans::mambo_plan(1));
    c.finish();
    CHECK(c.duration() == doctest::Approx(2.0));
    RenderOptions o;
    o.width = 192;
    o.height = 108;
    o.fps = 15;
    o.samples = 0;
    o.video = dir + "/duet.mp4";
    RenderResult r = render(c, o);
    CHECK(r.frames == 30);
    CHECK(r.audio.find("muxed") == 0);
    REQUIRE(fs::exists(o.video));
    // No temporary file is left beside it.
    int others = 0;
    for (const auto& e : fs::directory_iterator(dir)) others += e.path().filename().string()[0] == '.';
    CHECK(others == 0);
    auto streams = lines(program_output("ffprobe", {"-v", "error", "-show_entries", "stream=codec_type,duration", "-of", "csv=p=0", o.video}));
    REQUIRE(streams.size() == 2);
    int video = 0, audio = 0;
    for (const auto& s : streams) {
        auto comma = s.find(',');
        REQUIRE(comma != std::string::npos);
        std::string type = s.substr(0, comma);
        double seconds = std::stod(s.substr(comma + 1));
        video += type == "video";
        audio += type == "audio";
        CHECK(seconds == doctest::Approx(2.0).epsilon(0.05));
    }
    CHECK(video == 1);
    CHECK(audio == 1);
    auto frames = lines(program_output("ffprobe", {"-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                                                   "stream=nb_read_frames", "-of", "csv=p=0", o.video}));
    REQUIRE(frames.size() == 1);
    CHECK(std::stoi(frames[0]) == 30);
    // Same inputs, same bytes.
    std::string first = bytes_of(o.video);
    render(c, o);
    CHECK(bytes_of(o.video) == first);
}

TEST_CASE("the video's frames are the PNG frames, up to the encoder's loss" * doctest::test_suite("needs_ffmpeg")) {
    // The encoder converts each frame to yuv420p itself (yuv.h): colours, plane order and rows
    // must come out of ffmpeg's decoder as they went in. Moving dancers on the coloured floor.
    require_context();
    if (run_program("ffmpeg", {"-version"}) != 0) duet::test::skip("ffmpeg not installed (Debian's ffmpeg)");
    Couple c;
    c.leader = std::make_shared<Motion>(mannequin_motion(0, 0, 0, 2, 60, 1));
    c.partner = std::make_shared<Motion>(mannequin_motion(kPartnerDistance, 0, 3.14159265, 2, 60, 1));
    c.finish();
    std::string dir = duet::test::temp_dir("viewer-video-frames");
    RenderOptions o;
    o.width = 320;
    o.height = 180;
    o.fps = 10;
    o.to = 1.0;
    o.audio = false;
    o.frames = dir + "/drawn";
    o.video = dir + "/v.mkv";
    REQUIRE(render(c, o).frames == 10);
    fs::create_directories(dir + "/decoded");
    REQUIRE(run_program("ffmpeg", {"-v", "error", "-i", o.video, dir + "/decoded/%06d.png"}) == 0);
    for (int i = 1; i <= 10; ++i) {
        char name[32];
        std::snprintf(name, sizeof name, "%06d.png", i);
        INFO("frame " << i);
        Image drawn = decode_png(read_file(o.frames + "/frame_" + name), name);
        Image decoded = decode_png(bytes_of(dir + "/decoded/" + name), name);
        for (size_t k = 3; k < drawn.rgba.size(); k += 4) drawn.rgba[k] = 255;  // the video has no alpha (the HUD's box leaves some)
        // 1.47 here; ffmpeg's own conversion from RGBA (before yuv.h) gave 1.63 on the same frames.
        CHECK(mean_abs_difference(drawn, decoded) < 2.0);
    }
}

TEST_CASE("bad render options are refused with a message that names them") {
    Couple c = still_couple();
    RenderOptions o;
    o.frames = "unused";
    o.fps = 0;
    CHECK_THROWS_WITH_AS(render(c, o), doctest::Contains("fps"), Error);
    o.fps = 30;
    o.width = 5;
    CHECK_THROWS_WITH_AS(render(c, o), doctest::Contains("out of range"), Error);
    o.width = 321;
    o.video = "x.mp4";
    CHECK_THROWS_WITH_AS(render(c, o), doctest::Contains("even"), Error);
    RenderOptions none;
    CHECK_THROWS_WITH_AS(render(c, none), doctest::Contains("nothing to write"), Error);
}
