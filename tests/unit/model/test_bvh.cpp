// BVH reading and writing (bvh.h).
#include <doctest/doctest.h>

#include "test_support.h"

#include "duet/bvh.h"
#include "procedural_steps.h"

#include "duet/error.h"
#include "duet/files.h"

#include <cmath>
#include <filesystem>

using namespace duet;
using namespace duet::stepspace;
namespace fs = std::filesystem;

namespace {

const char* kSmall =
    "HIERARCHY\r\n"
    "ROOT\tHips\r\n"
    "{\r\n"
    "\tOFFSET 0 0 0\r\n"
    "\tCHANNELS 6 Yrotation Xposition Zposition Xrotation Yposition Zrotation\r\n"
    "\tJOINT Upper Leg\r\n"  // a name with a space
    "\t{\r\n"
    "\t\tOFFSET 1.5 -40 2\r\n"
    "\t\tCHANNELS 3 Xrotation Zrotation Yrotation\r\n"
    "\t\tEnd Site\r\n"
    "\t\t{\r\n"
    "\t\t\tOFFSET 0 -40 0\r\n"
    "\t\t}\r\n"
    "\t}\r\n"
    "}\r\n"
    "MOTION\r\n"
    "Frames:\t2\r\n"
    "Frame Time: 0.0333333\r\n"
    "90 1 2 0 3 0 10 20 30\r\n"
    "+0 1e1 -2 0 3 45 -10 -20 -30\r\n";

double max_world_error(const Motion& a, const Motion& b) {
    double worst = 0;
    for (int f = 0; f < a.frames(); ++f) {
        WorldPose wa = a.world_pose(f), wb = b.world_pose(f);
        for (int j = 0; j < a.joints(); ++j) {
            worst = std::max(worst, glm::length(wa.positions[size_t(j)] - wb.positions[size_t(j)]));
            worst = std::max(worst, glm::length(end_site_position(a.skeleton, wa, j) - end_site_position(b.skeleton, wb, j)));
        }
    }
    return worst;
}

} // namespace

TEST_CASE("BVH: channel orders, CRLF, tabs, names with spaces, End Sites, '+' numbers") {
    Motion m = parse_bvh(kSmall, "small.bvh");
    REQUIRE(m.joints() == 2);
    CHECK(m.skeleton.joints[1].name == "Upper Leg");
    CHECK(m.skeleton.joints[1].has_end_site);
    CHECK(m.frames() == 2);
    CHECK(m.frame_time == doctest::Approx(0.0333333));
    CHECK(m.root_positions[0] == glm::dvec3(1, 3, 2));
    CHECK(m.root_positions[1].x == doctest::Approx(10));
    // Frame 0: root Ry(90) turns the leg's +X offset component to -Z.
    WorldPose w = m.world_pose(0);
    CHECK(w.positions[1].x == doctest::Approx(1 + 2));
    CHECK(w.positions[1].z == doctest::Approx(2 - 1.5));
    CHECK(w.positions[1].y == doctest::Approx(3 - 40));
}

TEST_CASE("BVH: the unit scale multiplies lengths, not angles") {
    BvhOptions o;
    o.scale = 2.54;
    Motion m = parse_bvh(kSmall, "small.bvh", o);
    CHECK(m.skeleton.joints[1].offset.y == doctest::Approx(-40 * 2.54));
    CHECK(m.root_positions[0].y == doctest::Approx(3 * 2.54));
}

TEST_CASE("Euler angles round-trip in all six orders, gimbal lock included") {
    using C = Channel;
    const std::vector<std::vector<Channel>> orders{{C::Xrotation, C::Yrotation, C::Zrotation}, {C::Xrotation, C::Zrotation, C::Yrotation},
                                                   {C::Yrotation, C::Xrotation, C::Zrotation}, {C::Yrotation, C::Zrotation, C::Xrotation},
                                                   {C::Zrotation, C::Xrotation, C::Yrotation}, {C::Zrotation, C::Yrotation, C::Xrotation}};
    const double sets[][3] = {{10, 20, 30}, {-170, 80, 5}, {45, 90, 30}, {0, -90, 12}, {179, -33, -120}};
    for (const auto& order : orders)
        for (const auto& angles : sets) {
            glm::dquat q = rotation_from_channels(order, angles);
            double back[3];
            channels_from_rotation(order, q, back);
            glm::dquat r = rotation_from_channels(order, back);
            CHECK(std::abs(glm::dot(q, r)) == doctest::Approx(1.0).epsilon(1e-12));
        }
}

TEST_CASE("BVH: write then read reproduces every joint's world position to 1e-4 cm") {
    std::vector<ProceduralClip> clips = make_builtin_clips();
    REQUIRE(!clips.empty());
    const Motion& m = clips[2].motion;
    Motion back = parse_bvh(format_bvh(m), "back.bvh");
    CHECK(back.frames() == m.frames());
    CHECK(back.skeleton.names() == m.skeleton.names());
    CHECK(max_world_error(m, back) < 1e-4);
    // Writing is deterministic.
    CHECK(format_bvh(m) == format_bvh(back));
}

TEST_CASE("BVH: a T-pose first frame is detected, reported and can be dropped") {
    Motion m = make_builtin_clips()[0].motion;
    CHECK_FALSE(detect_tpose_first_frame(m));
    for (int j = 0; j < m.joints(); ++j) m.rotation(0, j) = glm::dquat(1, 0, 0, 0);
    std::string text = format_bvh(m);
    CHECK(parse_bvh(text, "t.bvh").tpose_first_frame);
    BvhOptions o;
    o.drop_tpose = true;
    CHECK(parse_bvh(text, "t.bvh", o).frames() == m.frames() - 1);
}

TEST_CASE("BVH: every broken file gives its expected message with the line number") {
    const std::string dir = test::source_dir() + "/tests/fixtures/bad/bvh";
    int checked = 0;
    for (const auto& e : fs::directory_iterator(dir)) {
        if (e.path().extension() != ".bvh") continue;
        std::string expected = read_file(fs::path(e.path()).replace_extension(".expected").string());
        while (!expected.empty() && (expected.back() == '\n' || expected.back() == '\r')) expected.pop_back();
        CAPTURE(e.path().string());
        if (expected.rfind("error: ", 0) == 0) expected = expected.substr(7);  // the bad-input convention
        CHECK_THROWS_WITH_AS(read_bvh(e.path().string()), doctest::Contains(expected.c_str()), Error);
        ++checked;
    }
    CHECK(checked >= 8);
}

TEST_CASE("BVH: truncating a valid file anywhere never crashes") {
    std::string text = format_bvh(make_builtin_clips()[0].motion, 2);
    for (size_t n = 0; n < 2000; n += 7) {
        try {
            parse_bvh(std::string_view(text).substr(0, n), "cut.bvh");
        } catch (const Error&) {
        }
    }
    CHECK_THROWS_AS(parse_bvh("", "empty.bvh"), Error);
}

TEST_CASE("BVH: every file in ../shared/mocap loads and round-trips to 1e-4 cm" * doctest::test_suite("needs_mocap")) {
    const std::string shared = test::require_shared("mocap");
    int files = 0;
    for (const auto& e : fs::directory_iterator(shared + "/mocap")) {
        if (e.path().extension() != ".bvh") continue;
        CAPTURE(e.path().string());
        Motion m = read_bvh(e.path().string());
        CHECK(m.frames() > 100);
        CHECK(m.skeleton.find("LeftFoot") >= 0);
        Motion back = parse_bvh(format_bvh(m), "back.bvh");
        CHECK(max_world_error(m, back) < 1e-4);
        ++files;
    }
    CHECK(files >= 18);
}

TEST_CASE("BVH: a file we write imports into Blender (where blender is installed)" * doctest::test_suite("needs_blender")) {
    if (std::system("command -v blender > /dev/null 2>&1") != 0) test::skip("blender is not installed");
    const std::string dir = test::temp_dir("blender");
    const std::string path = dir + "/mambo.bvh";
    write_bvh(path, make_builtin_clips()[0].motion);
    const std::string cmd = "blender -b --factory-startup --python-expr \"import bpy,sys; "
                            "r=bpy.ops.import_anim.bvh(filepath='" + path + "'); "
                            "sys.exit(0 if 'FINISHED' in r else 3)\" > " + dir + "/log 2>&1";
    CHECK(std::system(cmd.c_str()) == 0);
}
