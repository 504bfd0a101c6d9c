// procedural_steps.h: the project's own step model, which makes the built-in example steps.
//
// From a list of footsteps given as danceplan steps (active foot, X, Z relative to the support
// foot, Rot in degrees, docs/formats.md) it animates a skeleton with the CMU joint names, hierarchy
// and channel layout as a salsa body, with figures measured on the CMU salsa couples
// (procedural_steps.cpp, namespace figure): the weight follows the stepping foot with a lag, the
// knees give the hips a down-up of about 2 cm on every beat, lowest at each dancer's own lag after
// the touch-down, so that a couple does not bob in step (two-bone leg IK, duet/two_bone.h), Cuban
// hip motion (lateral shift, roll and yaw against the feet), a chest that counter-rotates and tilts, a heel-toe roll (toe-off with the toes bent, then a flat landing), a low swing whose
// ankle rises and falls in one smooth hump and that glides in, slow horizontally and vertically,
// over the last third before it lands, and free arms bent at the elbow that swing against the feet. A
// style seed varies the amplitudes per dancer and per beat. Because the model places the
// feet, the true contacts are known (the foot is flat wherever it is planted).
#pragma once

#include "contacts.h"

#include <cstdint>
#include <string>
#include <vector>

namespace duet::stepspace {

// One planned step in danceplan terms: `foot` 0 = left, 1 = right, 2 = no step (a pause).
struct PlannedStep {
    int foot = 2;
    double x = 0, z = 0;   // cm, where the active foot lands in the support foot's frame
    double rot = 0;        // degrees, active foot yaw relative to the support foot
};

struct ProceduralOptions {
    double beat = 0.35;        // seconds per beat (touch-downs fall on the beats)
    double swing = 0.5;        // fraction of a beat spent in the air
    double fps = 30;
    // cm the swinging foot's ankle rises at most, shared by the heel's toe-off and the ball's lift
    // (CMU salsa swing peak 5-6 cm; 5, not more, for the knees' acceleration in a half-beat swing)
    double lift = 5.0;
    int lead_in_beats = 1;     // standing still before the first step
    int lead_out_beats = 1;
    uint64_t style_seed = 1;   // the dancer's styling and per-beat variation; same seed, same clip
    bool follower = false;     // the follower's carriage (arms higher, elbows more bent, more hip)
};

struct ProceduralClip {
    std::string name;
    Motion motion;
    std::vector<Contact> contacts;  // the truth: when and where each foot is planted
};

// Animates the steps, one per beat.
ProceduralClip make_procedural_clip(const std::string& name, const std::vector<PlannedStep>& steps,
                                    const ProceduralOptions& options = {});

// The built-in example set: the leader moves of the salsa moves file (Mambo, Rumba, Cumbia,
// Diagonal, Pasito, TurnRight) with their step sizes and turns, danced twice: first by the
// leader ("mambo_leader", ...), then in the follower's own style ("mambo_follower", ...), so
// that the synthesis's role filter gives each dancer hers. (Partner steps are their mirror
// images, which the database adds by mirroring.)
std::vector<ProceduralClip> make_builtin_clips(const ProceduralOptions& options = {});

} // namespace duet::stepspace
