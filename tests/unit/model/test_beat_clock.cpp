// The one beat clock (duet/beat_clock.h): its precedence rule, and every plug-in on it — a
// hand-written plan without times, danced to a song with tempo changes, gets the same time for
// every beat in the footplan (stepspace), the hand-IK spans (ik) and the HUD (viewer).
#include <doctest/doctest.h>

#include "couple.h"
#include "hands.h"
#include "midi_reader.h"
#include "midi_writer.h"
#include "song_builder.h"

#include "duet/beat_clock.h"
#include "duet/footplan_convert.h"

#include <cmath>

using namespace duet;

namespace {

// 40 beats of 4/4: 120 bpm, 150 bpm from beat 9, 100 bpm from beat 21 (quarter = beat).
Song changing_song() {
    midi::MidiWriter w(480);
    w.meter(0, 4, 4);
    w.tempo(0, 120);
    w.tempo(8 * 480, 150);
    w.tempo(20 * 480, 100);
    w.note(1, 0, 0, 40 * 480, 60, 90);
    return midi::build_song(midi::read_midi(w.bytes(), "changing.mid"));
}

// The time of 0-based beat b of changing_song, counted by hand.
double expected_time(int b) {
    if (b <= 8) return b * 0.5;
    if (b <= 20) return 4.0 + (b - 8) * 0.4;
    return 4.0 + 12 * 0.4 + (b - 20) * 0.6;
}

// A plan as a person writes it: no Time attributes, a wrong BeatsPerSecond, one step per beat,
// both hands joined on every step.
DancePlan hand_written_plan(int beats) {
    DancePlan plan;
    plan.beats_per_second = 1;  // not the song's tempo: the song must win
    for (int i = 1; i <= beats; ++i) {
        PlanBeat b;
        b.song_beat = i - 1;
        PlanStep s;
        s.move = "Walk";
        s.beat_in_move = i - 1;
        s.foot = i % 2 ? kFootLeft : kFootRight;
        s.x = 10;
        s.z = i % 2 ? -20 : 20;
        s.ik.hand = IKHand::Both;
        b.leader = s;
        s.z = -s.z;
        s.foot = 1 - s.foot;
        b.partner = s;
        plan.beats.push_back(b);
    }
    return plan;
}

} // namespace

TEST_CASE("the clock: the song's grid first, then the plan's own times, then its BeatsPerSecond") {
    const Song song = changing_song();
    REQUIRE(song.beats.size() >= 40);
    DancePlan plan = hand_written_plan(4);
    plan.beats[1].time = 7.0;  // a written time
    const BeatClock with_song(&song, &plan), plan_only(nullptr, &plan);
    for (int b = 0; b < 40; ++b) CHECK(with_song.time(double(b)) == doctest::Approx(expected_time(b)).epsilon(1e-12));
    CHECK(with_song.time(8.5) == doctest::Approx(4.2));  // between beats through the tempo map
    CHECK(with_song.beat_at(4.2) == doctest::Approx(8.5));
    CHECK(with_song.bpm_at(4.1) == doctest::Approx(150));
    CHECK(plan_only.time(0.0) == 0.0);
    CHECK(plan_only.time(1.0) == 7.0);     // the plan's Time of beat 2
    CHECK(plan_only.time(2.0) == 2.0);     // BeatsPerSecond = 1
    CHECK(plan_only.time(PlanBeat{}) == 0.0);
    CHECK(BeatClock().time(3.0) == doctest::Approx(1.5));  // neither: 120 bpm
}

TEST_CASE("feet, hands and the HUD use one clock: the same time for every beat within 1 microsecond") {
    auto song = std::make_shared<Song>(changing_song());
    auto plan = std::make_shared<DancePlan>(hand_written_plan(36));
    const BeatClock clock(song.get(), plan.get());

    // The footplans (stepspace): every touch-down on its beat.
    const FootplanResult fp = make_footplans(*plan, *song);
    REQUIRE(fp.footplan.leader.steps.size() == 36);
    for (const Footstep& s : fp.footplan.leader.steps) {
        CHECK(std::abs(s.touch_down - expected_time(s.beat)) < 1e-6);
        CHECK(std::abs(s.touch_down - clock.time(double(s.beat))) < 1e-6);
    }
    // The hand-IK spans (ik): the held hands switch on at the first beat and each span ends on a
    // beat of the song.
    const ik::PlanKeys keys = ik::keys_from_plan(*plan, song.get());
    REQUIRE(keys.leader.hand[0].size() == 1);
    CHECK(std::abs(keys.leader.hand[0].front().start - expected_time(0)) < 1e-6);
    CHECK(std::abs(keys.leader.hand[0].front().end - expected_time(36)) < 1e-6);
    // The HUD (viewer): each plan beat's time.
    viewer::Couple c;
    c.song = song;
    c.plan = plan;
    c.finish();
    for (int beat = 0; beat < 36; ++beat) CHECK(std::abs(c.beat_time(beat) - expected_time(beat)) < 1e-6);
    CHECK(c.bpm_at(10.0) == doctest::Approx(100));
    // The chart's footprints (viewer) are the footplan's.
    REQUIRE(c.prints.steps.size() == 72);
    for (const viewer::Footprint& p : c.prints.steps) CHECK(std::abs(p.time - expected_time(p.song_beat)) < 1e-6);
}

TEST_CASE("the clock without a song: beat_at is time's inverse between beats, a written time included") {
    DancePlan plan = hand_written_plan(8);
    plan.beats_per_second = 2;  // a beat every 0.5 s ...
    plan.beats[4].time = 2.2;   // ... but beat 5 (0-based 4) written 0.2 s late
    const BeatClock clock(nullptr, &plan);
    CHECK(clock.time(3.5) == doctest::Approx(1.85));  // halfway from 1.5 s to 2.2 s
    CHECK(clock.beat_at(1.85) == doctest::Approx(3.5));
    CHECK(clock.bpm_at(1.85) == doctest::Approx(60 / 0.7));
    for (double beat : {0.25, 1.5, 3.5, 4.75, 6.0, 7.2}) {
        CAPTURE(beat);
        CHECK(clock.beat_at(clock.time(beat)) == doctest::Approx(beat));
    }
}
