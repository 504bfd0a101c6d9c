// duet/danceplan.h: a danceplan — paired leader/partner footsteps, one entry per beat (thesis 3.1).
//
// Filled by the danceplan plug-in (generated from rules + moves + a Song, or read from a
// danceplan.xml); read by stepspace (footplans), ik (hand states) and the viewer. Data only:
// the reader, writer and generator live in plugins/danceplan.
//
// Conventions (docs/formats.md): a step's x, z are where the active foot lands relative to the
// support foot, in the support foot's frame (+x forward, +z right, centimetres), already
// multiplied out (direction x size); rot is the active foot's yaw relative to the support foot,
// degrees, (-180, 180]. Each dancer's step is in that dancer's own frame.
//
// Beats are 0-based here, like every beat inside the types (Song, BeatClock, Footstep): the plan
// file's 1-based DanceBeat and MoveBeat are converted where the file is read and written
// (plugins/danceplan/plan_xml.cpp, plan_scan.cpp), in messages that quote them, and at the Lua
// bindings, which show them 1-based as the file does.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace duet {

// Which hands are under IK during a step. The plan file's IK attribute holds the number:
// 0 = none (the appendix plan writes 0 for TurnRight_P, whose steps have no <IK>), 1 = both
// (the appendix writes 1 for Mambo_P's <IK Hand="Both">), 2 = left, 3 = right.
enum class IKHand : int { None = 0, Both = 1, Left = 2, Right = 3 };

// "None", "Both", "Left", "Right".
const char* ik_hand_name(IKHand hand);
// The hand for a moves file's Hand attribute ("Both", "Left", "Right"; case-insensitive);
// false when it names none of them.
bool ik_hand_from_name(std::string_view name, IKHand& hand);

// How joined hands hold each other (the moves file's <IK Grip>, the plan file's IKGrip):
// Palm = open hands, palms touching (the leader's up, the partner's down); Cup = the leader's
// fingers hold the partner's from below; Closed = the closed hold: the leader's right hand on
// the partner's back at shoulder-blade height, her left hand on his right shoulder, his left
// and her right joined at about shoulder height.
enum class Grip : int { Palm = 0, Cup = 1, Closed = 2 };

// "palm", "cup", "closed".
const char* grip_name(Grip grip);

struct IKState {
    IKHand hand = IKHand::None;
    std::string target = "Opposite";  // the other dancer's corresponding wrist by default
    Grip grip = Grip::Palm;
    bool on() const { return hand != IKHand::None; }
    bool operator==(const IKState&) const = default;
};

// Foot codes of a step (the moves and plan files' Foot attribute).
constexpr int kFootLeft = 0;
constexpr int kFootRight = 1;
constexpr int kFootNone = 2;  // a null step: nobody moves on this beat

// One dancer's step on one beat.
struct PlanStep {
    std::string move;   // the move this step belongs to (ParentMove)
    int beat_in_move = 0;  // 0-based beat inside that move (the file's MoveBeat - 1)
    int foot = kFootNone;
    double x = 0, z = 0, rot = 0;
    IKState ik;
    bool operator==(const PlanStep&) const = default;
};

// One beat of the plan: a leader step and a partner step, each present or absent.
struct PlanBeat {
    int song_beat = 0;            // 0-based song beat index (the file's DanceBeat - 1)
    std::optional<double> time;   // seconds from the start of the song (our files' Time)
    std::optional<PlanStep> leader;
    std::optional<PlanStep> partner;
    // The steps on the "and" after this beat (half a beat later; a moves file's Beat="4.5"), of
    // the same move and MoveBeat as the beat's own step; absent for most beats.
    std::optional<PlanStep> leader_and;
    std::optional<PlanStep> partner_and;
    int line = 0;                 // where it was read from (0: made in memory); not compared

    bool operator==(const PlanBeat& o) const {
        return song_beat == o.song_beat && time == o.time && leader == o.leader && partner == o.partner &&
               leader_and == o.leader_and && partner_and == o.partner_and;
    }
};

// The plan file's 1-based numbers, for the file itself and for messages that quote it.
inline int dance_beat(const PlanBeat& b) { return b.song_beat + 1; }    // DanceBeat
inline int move_beat(const PlanStep& s) { return s.beat_in_move + 1; }  // MoveBeat

struct DancePlan {
    int moves = 0;                      // Moves: number of leader moves in the plan
    double beats_per_second = 1;        // BeatsPerSecond: the song's mean tempo
    std::optional<uint64_t> seed;       // Seed: the generator's seed (absent when hand-written)
    std::optional<std::string> song;    // Song: path of the song it was made for
    std::optional<int> still_beats;     // StillBeats: song beats after the last move, undanced
    std::vector<PlanBeat> beats;        // in increasing beat order
    std::string source;                 // file it was read from ("" in memory); not compared
    std::vector<std::string> warnings;  // what generation reported; not saved, not compared

    bool operator==(const DancePlan& o) const {
        return moves == o.moves && beats_per_second == o.beats_per_second && seed == o.seed &&
               song == o.song && still_beats == o.still_beats && beats == o.beats;
    }

    // A beat's time: its own, else from BeatsPerSecond counted from song beat 0 at time 0.
    double time_of(const PlanBeat& b) const;
    // The song's beat count the plan covers: the last beat plus the still beats after it.
    int song_beats() const;
};

} // namespace duet
