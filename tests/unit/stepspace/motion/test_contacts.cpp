// Footstep detection (contacts.h) against the procedural model, where the truth is known,
// and on the CMU salsa clips, where it is checked against an independent count.
#include <doctest/doctest.h>

#include "test_support.h"

#include "duet/bvh.h"
#include "contacts.h"
#include "procedural_steps.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

using namespace duet;
using namespace duet::stepspace;
namespace fs = std::filesystem;

namespace {

// Every true contact matched by exactly one detected contact of the same foot, both ends
// within `tolerance` frames; every detected contact matched (no false ones).
void check_against_truth(const std::vector<Contact>& truth, const std::vector<Contact>& found, int tolerance) {
    std::vector<int> used(found.size(), 0);
    for (const Contact& t : truth) {
        int matches = 0;
        for (size_t i = 0; i < found.size(); ++i) {
            const Contact& d = found[i];
            if (d.foot != t.foot || d.last < t.first || d.first > t.last) continue;
            ++matches;
            ++used[i];
            CHECK(std::abs(d.first - t.first) <= tolerance);
            CHECK(std::abs(d.last - t.last) <= tolerance);
            CHECK(std::hypot(d.position.x - t.position.x, d.position.z - t.position.z) < 1.0);
            CHECK(std::abs(wrap_angle(d.yaw - t.yaw)) < 0.02);
        }
        CHECK(matches == 1);
    }
    for (int u : used) CHECK(u == 1);
}

} // namespace

TEST_CASE("contacts on the procedural clips: all found within 2 frames, none false") {
    for (const ProceduralClip& clip : make_builtin_clips()) {
        CAPTURE(clip.name);
        ContactResult r = detect_contacts(clip.motion);
        check_against_truth(clip.contacts, r.contacts, 2);
        CHECK(r.contacts.size() == clip.contacts.size());
    }
}

TEST_CASE("contacts on the built-in media files (read back from BVH) match the model") {
    const std::string dir = test::source_dir() + "/media/steps";
    for (const ProceduralClip& clip : make_builtin_clips()) {
        const std::string path = dir + "/" + clip.name + ".bvh";
        REQUIRE_MESSAGE(fs::exists(path), "missing built-in step file " << path << " (run media/steps/make_steps.lua)");
        Motion m = read_bvh(path);
        check_against_truth(clip.contacts, detect_contacts(m).contacts, 2);
    }
}

TEST_CASE("contacts at 60 fps and with a T-pose first frame") {
    ProceduralOptions o;
    o.fps = 60;
    ProceduralClip clip = make_builtin_clips(o)[3];  // diagonal: same-foot steps over a long stance
    check_against_truth(clip.contacts, detect_contacts(clip.motion).contacts, 2);
    Motion m = clip.motion;
    m.tpose_first_frame = true;  // frame 0 is then ignored
    ContactResult r = detect_contacts(m);
    REQUIRE(!r.contacts.empty());
    CHECK(r.contacts.front().first == 1);
}

TEST_CASE("two_mode_threshold splits two clusters") {
    std::vector<double> v;
    for (int i = 0; i < 100; ++i) v.push_back(1 + 0.01 * i);
    for (int i = 0; i < 60; ++i) v.push_back(20 + 0.05 * i);
    double t = two_mode_threshold(v, 0, 30);
    CHECK(t > 2);
    CHECK(t < 20);
}

TEST_CASE("contacts on the CMU salsa clips: rate per foot, duration, against a speed-excursion count" * doctest::test_suite("needs_mocap")) {
    const std::string shared = test::require_shared("mocap/cmu_60_01_salsa_leader.bvh");
    for (const auto& e : fs::directory_iterator(shared + "/mocap")) {
        const std::string name = e.path().filename().string();
        if (name.find("salsa") == std::string::npos) continue;
        Motion m = read_bvh(e.path().string());
        ContactResult r = detect_contacts(m);
        const double seconds = m.frames() * m.frame_time;
        for (int side = 0; side < 2; ++side) {
            int n = 0;
            double held = 0;
            for (const Contact& c : r.contacts)
                if (int(c.foot) == side) ++n, held += c.frames() * m.frame_time;
            // Independent count: excursions of the foot's speed above 60 cm/s after a rest
            // below 20 cm/s (each swing is one).
            FootTrack t = foot_track(m, find_foot_joints(m.skeleton, Foot(side)));
            int swings = 0;
            bool resting = true;
            for (double v : t.speed) {
                if (resting && v > 60) ++swings, resting = false;
                else if (!resting && v < 20) resting = true;
            }
            char line[200];
            std::snprintf(line, sizeof line, "%s %s: %.2f contacts/s, mean %.2f s, %.2f swings/s", name.c_str(),
                          side ? "right" : "left", n / seconds, held / n, swings / seconds);
            MESSAGE(line);
            CHECK(n / seconds > 0.6);
            CHECK(n / seconds < 1.5);
            CHECK(std::abs(n - swings) <= 0.25 * swings + 3);
        }
    }
}
