// The step database (step_database.h): building, queries, the cache file.
#include <doctest/doctest.h>

#include "test_support.h"

#include "duet/bvh.h"
#include "procedural_steps.h"
#include "step_database.h"

#include "duet/error.h"
#include "duet/files.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace duet;
using namespace duet::stepspace;
namespace fs = std::filesystem;

namespace {
StepDatabase procedural_database() {
    StepDatabase db;
    for (ProceduralClip& c : make_builtin_clips()) db.add_clip(std::make_shared<Motion>(std::move(c.motion)), "procedural:" + c.name);
    return db;
}
} // namespace

TEST_CASE("database: mirrored copies double the steps; a query finds a step's own parameters") {
    StepDatabase db = procedural_database();
    REQUIRE(db.size() > 0);
    CHECK(db.size() % 2 == 0);
    int mirrored = 0;
    for (const Step& s : db.steps()) mirrored += s.mirrored;
    CHECK(mirrored * 2 == db.size());
    for (int i : {0, 7, db.size() - 1}) {
        const Step& s = db.steps()[size_t(i)];
        std::vector<StepMatch> m = db.query(s.params, s.foot, 3);
        REQUIRE(!m.empty());
        CHECK(m[0].distance == doctest::Approx(0));
        CHECK(db.steps()[size_t(m[0].step)].foot == s.foot);
        for (size_t k = 1; k < m.size(); ++k) CHECK(m[k].distance >= m[k - 1].distance);
    }
}

TEST_CASE("database: a 90-degree left turn query, on placements only, picks a turning example") {
    StepDatabase db = procedural_database();
    StepParams p;
    p.f0z = -20, p.f1x = -35, p.f1z = -15, p.f1yaw = M_PI / 2;
    std::array<double, StepParams::size> placements_only{1, 1, 1, 1, 1, 1, 0, 0, 0, 0};
    std::vector<StepMatch> m = db.query(p, Foot::Left, 1, placements_only);
    REQUIRE(m.size() == 1);
    CHECK(db.steps()[size_t(m[0].step)].params.f1yaw == doctest::Approx(M_PI / 2).epsilon(0.05));
    // The right-foot mirror of it turns right.
    p.f0z = 20, p.f1z = 15, p.f1yaw = -M_PI / 2;
    m = db.query(p, Foot::Right, 1, placements_only);
    CHECK(db.steps()[size_t(m[0].step)].params.f1yaw == doctest::Approx(-M_PI / 2).epsilon(0.05));
}

TEST_CASE("database: cache save and load reproduce it exactly; a changed clip is refused") {
    const std::string dir = test::temp_dir("stepdb");
    const std::string clip = dir + "/mambo.bvh";
    write_bvh(clip, make_builtin_clips()[0].motion, 3);
    StepDatabase db = StepDatabase::from_files({clip});
    REQUIRE(db.size() > 0);
    db.save(dir + "/steps.cache");
    StepDatabase back = StepDatabase::load(dir + "/steps.cache");
    CHECK(back.serialize() == db.serialize());
    CHECK(back.size() == db.size());
    CHECK(back.motion(0)->frames() == db.motion(0)->frames());
    std::vector<StepMatch> a = db.query(db.steps()[3].params, db.steps()[3].foot, 4), b = back.query(db.steps()[3].params, db.steps()[3].foot, 4);
    REQUIRE(a.size() == b.size());
    for (size_t i = 0; i < a.size(); ++i) CHECK(a[i].step == b[i].step);
    // Change the clip: the cache no longer matches it.
    {
        std::ofstream grow(clip, std::ios::app);  // the test edits the input behind the program's back
        grow << "\n\n";
    }
    CHECK_THROWS_WITH_AS(StepDatabase::load(dir + "/steps.cache"), doctest::Contains("rebuild the cache"), Error);
}

TEST_CASE("database: a broken cache file names the line") {
    CHECK_THROWS_WITH_AS(StepDatabase::parse("duet-stepdb 1\nclips 1\nclip 10 5 x 1 0 a.bvh\n", "c.cache"),
                         doctest::Contains("c.cache:3: 'x' (expected a frame time)"), Error);
    CHECK_THROWS_WITH_AS(StepDatabase::parse("duet-stepdb 2\n", "c.cache"), doctest::Contains("c.cache:1"), Error);
    CHECK_THROWS_WITH_AS(StepDatabase::parse("duet-stepdb 1\nclips 99999999\n", "c.cache"), doctest::Contains("c.cache:2"), Error);
}

TEST_CASE("database: the built-in set loads from media/steps") {
    StepDatabase db = builtin_database();
    CHECK(db.clips().size() == make_builtin_clips().size());
    CHECK(db.size() >= 70);
}

TEST_CASE("database from the CMU salsa clips: step-parameter ranges" * doctest::test_suite("needs_mocap")) {
    const std::string shared = test::require_shared("mocap/cmu_60_01_salsa_leader.bvh");
    std::vector<std::string> paths;
    for (int i = 1; i <= 8; ++i) {
        char name[64];
        std::snprintf(name, sizeof name, "/mocap/cmu_60_%02d_salsa_leader.bvh", i);
        paths.push_back(shared + name);
    }
    StepDatabase db = StepDatabase::from_files(paths);
    CHECK(db.size() > 300);
    // Ranges: 5th-95th percentile of |f1| distance from the support, swing time, turn.
    std::vector<double> dist, swing, turn;
    for (const Step& s : db.steps()) {
        dist.push_back(std::hypot(s.params.f1x, s.params.f1z));
        swing.push_back(s.params.swing);
        turn.push_back(std::abs(s.params.f1yaw) * 180 / M_PI);
    }
    auto pct = [](std::vector<double> v, double p) {
        std::sort(v.begin(), v.end());
        return v[size_t(p * double(v.size() - 1))];
    };
    char line[300];
    std::snprintf(line, sizeof line, "CMU leader steps: %d; f1 distance p5 %.1f median %.1f p95 %.1f cm; swing p5 %.2f median %.2f p95 %.2f s; |turn| median %.1f p95 %.1f deg",
                  db.size(), pct(dist, 0.05), pct(dist, 0.5), pct(dist, 0.95), pct(swing, 0.05), pct(swing, 0.5), pct(swing, 0.95), pct(turn, 0.5), pct(turn, 0.95));
    MESSAGE(line);
    // Feet stand apart (hip width) and salsa steps are short: the active foot lands 10-60 cm
    // from the support in most steps, after a swing of a fraction of a second.
    CHECK(pct(dist, 0.5) > 10);
    CHECK(pct(dist, 0.5) < 60);
    CHECK(pct(swing, 0.5) > 0.15);
    CHECK(pct(swing, 0.5) < 0.8);
    CHECK(pct(turn, 0.5) < 45);
}
