// The scene at a time: bodies, joined hands, the footprints' states, the HUD's values.
#include <doctest/doctest.h>

#include "camera.h"
#include "mannequin.h"
#include "plans.h"
#include "scene.h"

#include <memory>

using namespace duet;
using namespace duet::viewer;

namespace {

Couple mambo_couple(bool with_song) {
    Couple c;
    c.leader = std::make_shared<Motion>(mannequin_motion(0, 0, 0, 4, 30, 1));
    c.partner = std::make_shared<Motion>(mannequin_motion(duet::kPartnerDistance, 0, 3.14159265, 4, 30, 1));
    c.plan = std::make_shared<DancePlan>(plans::mambo_plan(2));
    if (with_song) c.song = std::make_shared<Song>(plans::steady_song(24, 180));
    c.finish();
    return c;
}

int count_colour(const Scene& s, const glm::vec3& c) {
    int n = 0;
    for (const auto& cap : s.capsules) n += cap.colour == c;
    return n;
}

} // namespace

TEST_CASE("each body is one skinned mesh in its dancer's colour, hands linked when the plan joins them") {
    Couple c = mambo_couple(false);
    Scene s = build_scene(c, 0.1);
    REQUIRE(s.bodies.size() == 2);
    CHECK(s.bodies[0].colour == s.palette.leader);
    CHECK(s.bodies[1].colour == s.palette.partner);
    CHECK(s.bodies[0].mesh == c.leader_body);
    CHECK(c.partner_body == c.leader_body);  // one skeleton, one body
    CHECK(s.bodies[0].positions.size() == size_t(c.leader_body->vertices()));
    CHECK(count_colour(s, s.palette.hands) == 2);  // IK Both: two links
    // The leader's head is up near 167 cm, his soles on the floor, and he is posed (his arms
    // forward and down, no longer the rest pose's T).
    float top = 0, bottom = 1e9f, reach = 0;
    for (const glm::vec3& p : s.bodies[0].positions) {
        top = std::max(top, p.y);
        bottom = std::min(bottom, p.y);
        reach = std::max(reach, std::abs(p.z));
    }
    CHECK(top == doctest::Approx(167).epsilon(0.03));
    CHECK(std::abs(bottom) < 3.5f);
    CHECK(reach < 60);
    // The partner stands 70 cm away.
    glm::vec3 centre(0.0f);
    for (const glm::vec3& p : s.bodies[1].positions) centre += p / float(s.bodies[1].positions.size());
    CHECK(centre.x == doctest::Approx(duet::kPartnerDistance).epsilon(0.1));
}

TEST_CASE("no hands are linked before the first beat or when the plan has none") {
    Couple c = mambo_couple(false);
    for (auto& b : const_cast<DancePlan&>(*c.plan).beats) b.leader->ik.hand = b.partner->ik.hand = IKHand::None;
    CHECK(count_colour(build_scene(c, 1.0), Palette{}.hands) == 0);
}

TEST_CASE("the current and next footprints of each dancer are marked, older ones fade") {
    Couple c = mambo_couple(false);
    double t = c.beat_time(1) + 0.01;  // just after DanceBeat 2
    Scene s = build_scene(c, t);
    int current = 0, next = 0;
    for (const auto& p : s.prints) {
        if (p.state == PrintState::Current) {
            ++current;
            CHECK(p.print.song_beat == 1);
        }
        if (p.state == PrintState::Next) {
            ++next;
            CHECK(p.print.song_beat == 2);
        }
        if (p.state == PrintState::Past) CHECK(p.alpha < 0.5f);
    }
    CHECK(current == 2);
    CHECK(next == 2);
    // Labels carry the beat numbers of the prints shown.
    REQUIRE(!s.labels.empty());
    CHECK(s.labels.size() == s.prints.size());
}

TEST_CASE("the HUD counts 1-8 over two bars of the song and names the moves") {
    Couple c = mambo_couple(true);
    Hud h = hud_at(c, c.song->beats[5].time + 0.05);  // the 6th beat: bar 2, beat 2
    CHECK(h.bar == 2);
    CHECK(h.count == 6);
    CHECK(h.bpm == doctest::Approx(180));
    CHECK(h.leader_move == "Mambo (6)");
    CHECK(h.partner_move == "Mambo_P (6)");
    Hud h9 = hud_at(c, c.song->beats[8].time + 0.05);
    CHECK(h9.count == 1);
    CHECK(h9.bar == 3);
    CHECK(h.lines().size() == 3);
    CHECK(h.lines()[0].find("bar 2") != std::string::npos);
}

TEST_CASE("without a song the HUD counts from the plan's tempo") {
    Couple c = mambo_couple(false);
    Hud h = hud_at(c, 10.0 / 3.0 + 0.01);  // beat index 10 at 3 beats a second
    CHECK(h.count == 3);
    CHECK(h.bar == 3);
    CHECK(h.bpm == doctest::Approx(180));
}

TEST_CASE("camera presets: the top view looks straight down, orbit limits the pitch") {
    Camera top = Camera::of(CameraPreset::Top);
    glm::vec3 e = top.eye();
    CHECK(e.y > 500);
    CHECK(std::abs(e.x - top.target.x) < 20);
    Camera c;
    c.orbit(0, 10);
    CHECK(c.pitch <= 1.55f);
    c.zoom(100);
    CHECK(c.distance <= 3000);
    // The front view puts the leader (x = 0) left of the partner (x = 70) on screen.
    Camera f = Camera::of(CameraPreset::Front);
    glm::mat4 vp = f.projection(16.0f / 9) * f.view();
    glm::vec4 a = vp * glm::vec4(0, 100, 0, 1), b = vp * glm::vec4(70, 100, 0, 1);
    CHECK(a.x / a.w < b.x / b.w);
}
