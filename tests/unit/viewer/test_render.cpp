// Rendering checked by pixels: each dancer's colour where its body is, the floor, the sky, the
// footprints, a reference image, and the same picture from both kinds of context.
#include <doctest/doctest.h>

#include "gl_support.h"
#include "plans.h"
#include "test_support.h"

#include "duet/files.h"

#include <cstdlib>
#include <filesystem>

using namespace duet;
using namespace duet::viewer;
using namespace duet::viewer::gltest;

namespace {

RenderOptions small(CameraPreset cam, bool hud = false) {
    RenderOptions o;
    o.width = 320;
    o.height = 180;
    o.samples = 0;
    o.camera = cam;
    o.hud = hud;
    return o;
}

const uint8_t* px(const Image& img, glm::ivec2 p) {
    REQUIRE(p.x >= 0);
    REQUIRE(p.y >= 0);
    REQUIRE(p.x < img.width);
    REQUIRE(p.y < img.height);
    return img.at(p.x, p.y);
}

bool bluish(const uint8_t* p) { return p[2] > p[0] + 60 && p[2] > p[1] + 30; }
bool reddish(const uint8_t* p) { return p[0] > p[2] + 60 && p[0] > p[1] + 40; }
// The reference bounds (see the reference image case).
constexpr double kMeanBound = 0.015;
constexpr int kPixelBound = 10;

bool greyish(const uint8_t* p) { return std::abs(p[0] - p[2]) < 16 && std::abs(p[0] - p[1]) < 16 && p[0] > 60; }

} // namespace

TEST_CASE("a known pose: the leader blue at his chest, the partner red at hers, the floor grey, the sky dark") {
    require_context();
    Couple c = still_couple();
    RenderOptions o = small(CameraPreset::Front);
    Image img = snapshot(c, 0.0, o);
    Camera cam = Camera::of(CameraPreset::Front);
    glm::vec3 lc = joint_at(*c.leader, "Spine", 0), pc = joint_at(*c.partner, "Spine", 0);
    // Seen from +Z the bodies stand side by side; sample each trunk a little towards its own side.
    CHECK(bluish(px(img, project(cam, lc + glm::vec3(-4, 0, 0), o.width, o.height))));
    CHECK(reddish(px(img, project(cam, pc + glm::vec3(4, 0, 0), o.width, o.height))));
    CHECK(greyish(px(img, project(cam, {35, 0, 150}, o.width, o.height))));
    const uint8_t* sky = img.at(o.width / 2, 2);
    CHECK(sky[0] < 40);
    CHECK(sky[2] < 50);
    // Nothing blue or red far from the dancers (the floor's left and right edges).
    CHECK(!bluish(img.at(5, o.height - 5)));
    CHECK(!reddish(img.at(o.width - 5, o.height - 5)));
}

TEST_CASE("the current footprints appear in their dancer's colour on the floor") {
    require_context();
    Couple c;
    c.plan = std::make_shared<DancePlan>(plans::mambo_plan(1));
    c.finish();
    RenderOptions o = small(CameraPreset::Top);
    o.width = 360;
    o.height = 360;
    double t = c.beat_time(0) + 0.05;
    Image img = snapshot(c, t, o);
    Camera cam = Camera::of(CameraPreset::Top);
    const Footprint* leader = nullptr;
    const Footprint* partner = nullptr;
    for (const auto& p : c.prints.steps) {
        if (p.song_beat != 0) continue;
        (p.dancer == Dancer::Leader ? leader : partner) = &p;
    }
    REQUIRE(leader);
    REQUIRE(partner);
    CHECK(bluish(px(img, project(cam, {float(leader->x) - 8, 0, float(leader->z)}, o.width, o.height))));
    CHECK(reddish(px(img, project(cam, {float(partner->x) + 8, 0, float(partner->z)}, o.width, o.height))));
    // With footprints off, the same spot is floor.
    o.scene.footprints = false;
    Image bare = snapshot(c, t, o);
    CHECK(greyish(px(bare, project(cam, {float(leader->x) - 8, 0, float(leader->z)}, o.width, o.height))));
}

// Pixels of `a` that differ from `b` by more than `threshold` in some colour channel.
int pixels_differing(const Image& a, const Image& b, int threshold) {
    REQUIRE(a.width == b.width);
    REQUIRE(a.height == b.height);
    int n = 0;
    for (size_t i = 0; i + 3 < a.rgba.size(); i += 4)
        for (size_t k = 0; k < 3; ++k)
            if (std::abs(int(a.rgba[i + k]) - int(b.rgba[i + k])) > threshold) {
                ++n;
                break;
            }
    return n;
}

// The reference image tests/unit/viewer/reference/couple_front_320x180.png is committed and a
// normal run only reads it: a missing reference is a failure. To change it on purpose (after a
// deliberate change to the look), a developer runs
//   DUET_UPDATE_REFERENCE=1 tests/unit/viewer/run_headless.sh build/tests/viewer_gl_tests -tc='a reference*'
// which writes the file and then fails, so that an update run never passes; look at the new image,
// rerun without the variable and commit it.
// The bounds: on llvmpipe (Mesa, as in CI) the render matches its reference exactly (mean 0,
// 0 pixels). Measured with the breakages of tests/mutation/mutations.txt (the body mesh of
// host/model/body_mesh.cpp, the shadows of plugins/viewer/scene.cpp): arms 1 cm thinner (forearm
// radius 3.8 -> 2.8, upper arm 4.6 -> 3.4) give 0.069 and 81 pixels, no head 0.040 and 68, no
// shadows 0.042 and 16; each fails both bounds. The slack is for another driver's edge anti-aliasing.
TEST_CASE("a reference image matches within a tolerance") {
    require_context();
    Couple c = still_couple();
    c.plan = std::make_shared<DancePlan>(plans::mambo_plan(1));
    c.finish();
    RenderOptions o = small(CameraPreset::Front, true);
    o.samples = 4;
    Image img = snapshot(c, 0.5, o);
    std::string ref = duet::test::source_dir() + "/tests/unit/viewer/reference/couple_front_320x180.png";
    if (std::getenv("DUET_UPDATE_REFERENCE")) {
        write_file_atomic(ref, encode_png(img, 9));
        FAIL("DUET_UPDATE_REFERENCE: wrote " << ref << "; check it, then rerun without the variable");
    }
    REQUIRE_MESSAGE(std::filesystem::exists(ref), ref << " is missing: it is committed, never written by a test run");
    Image want = decode_png(read_file(ref), ref);
    double diff = mean_abs_difference(img, want);
    int differing = pixels_differing(img, want, 40);
    MESSAGE("mean absolute difference from the reference: " << diff << ", " << differing << " pixels off by > 40");
    CHECK(diff < kMeanBound);
    CHECK(differing < kPixelBound);
    // And the comparison can fail: the same scene a beat later differs.
    Image later = snapshot(c, 1.2, o);
    CHECK(mean_abs_difference(later, want) > 0.05);
}

// A frame of the video path (render(): no multisampling, the follow camera, the HUD, read back
// through pixel buffers) against tests/unit/viewer/reference/video_frame_320x180.png, made and
// updated as the reference above. Speed work on the renderer must not change a pixel: on llvmpipe
// the frame must equal its reference exactly (checked when the reference was made: the renderer
// of before the bodies' own buffers and shader drew this very image), elsewhere within the bounds.
TEST_CASE("a video frame matches its reference, exactly on llvmpipe") {
    require_context();
    Couple c;
    c.leader = std::make_shared<Motion>(mannequin_motion(0, 0, 0, 2, 60, 1));
    c.partner = std::make_shared<Motion>(mannequin_motion(duet::kPartnerDistance, 0, 3.14159265358979, 2, 60, 1));
    c.plan = std::make_shared<DancePlan>(plans::mambo_plan(1));
    c.finish();
    RenderOptions o = small(CameraPreset::Follow, true);
    o.fps = 10;
    o.from = 0.9;
    o.to = 1.0;
    o.frames = duet::test::temp_dir("viewer-video-reference");
    RenderResult r = render(c, o);
    REQUIRE(r.frames == 1);
    Image img = decode_png(read_file(o.frames + "/frame_000001.png"), "frame_000001.png");
    std::string ref = duet::test::source_dir() + "/tests/unit/viewer/reference/video_frame_320x180.png";
    if (std::getenv("DUET_UPDATE_REFERENCE")) {
        write_file_atomic(ref, encode_png(img, 9));
        FAIL("DUET_UPDATE_REFERENCE: wrote " << ref << "; check it, then rerun without the variable");
    }
    REQUIRE_MESSAGE(std::filesystem::exists(ref), ref << " is missing: it is committed, never written by a test run");
    Image want = decode_png(read_file(ref), ref);
    const int differing = pixels_differing(img, want, 0);
    MESSAGE(r.context << ": " << differing << " pixels differ from the reference");
    if (r.context.find("llvmpipe") != std::string::npos) CHECK(differing == 0);
    CHECK(mean_abs_difference(img, want) < kMeanBound);
    CHECK(pixels_differing(img, want, 40) < kPixelBound);
}

// Both kinds of context must exist: the suite needs_egl_glfw (tests/unit/test_support.h).
TEST_CASE("EGL and a hidden GLFW window under Xvfb draw the same picture" * doctest::test_suite("needs_egl_glfw")) {
    require_context();
    Couple c = still_couple();
    RenderOptions o = small(CameraPreset::Follow, true);
    o.context = "egl";
    Image egl, glfw;
    try {
        egl = snapshot(c, 0.3, o);
    } catch (const Error& e) {
        duet::test::skip(std::string("no EGL context here: ") + e.what());
    }
    o.context = "glfw";
    try {
        glfw = snapshot(c, 0.3, o);
    } catch (const Error& e) {
        duet::test::skip(std::string("no GLFW context here (no X server?): ") + e.what());
    }
    CHECK(mean_abs_difference(egl, glfw) < 1.0);
}
