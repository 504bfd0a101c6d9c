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
    double t = c.beat_time(1) + 0.05;
    Image img = snapshot(c, t, o);
    Camera cam = Camera::of(CameraPreset::Top);
    const Footprint* leader = nullptr;
    const Footprint* partner = nullptr;
    for (const auto& p : c.prints.steps) {
        if (p.beat != 1) continue;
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

TEST_CASE("a reference image matches within a tolerance") {
    require_context();
    Couple c = still_couple();
    c.plan = std::make_shared<DancePlan>(plans::mambo_plan(1));
    c.finish();
    RenderOptions o = small(CameraPreset::Front, true);
    o.samples = 4;
    Image img = snapshot(c, 0.5, o);
    std::string ref = duet::test::source_dir() + "/tests/unit/viewer/reference/couple_front_320x180.png";
    if (std::getenv("DUET_UPDATE_REFERENCE") || !std::filesystem::exists(ref)) {
        std::filesystem::create_directories(std::filesystem::path(ref).parent_path());
        write_file_atomic(ref, encode_png(img, 9));
        MESSAGE("wrote the reference image " << ref);
    }
    Image want = decode_png(read_file(ref), ref);
    double diff = mean_abs_difference(img, want);
    MESSAGE("mean absolute difference from the reference: " << diff);
    CHECK(diff < 2.0);
    // And the comparison can fail: the same scene a beat later differs.
    Image later = snapshot(c, 1.2, o);
    CHECK(mean_abs_difference(later, want) > 0.05);
}

TEST_CASE("EGL and a hidden GLFW window under Xvfb draw the same picture") {
    require_context();
    Couple c = still_couple();
    RenderOptions o = small(CameraPreset::Follow, true);
    o.context = "egl";
    Image egl, glfw;
    try {
        egl = snapshot(c, 0.3, o);
    } catch (const Error& e) {
        MESSAGE("no EGL context here: " << e.what());
        return;
    }
    o.context = "glfw";
    try {
        glfw = snapshot(c, 0.3, o);
    } catch (const Error& e) {
        MESSAGE("no GLFW context here (no X server?): " << e.what());
        return;
    }
    CHECK(mean_abs_difference(egl, glfw) < 1.0);
}
