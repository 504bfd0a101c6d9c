// procedural_steps.h: the project's own step model, which makes the built-in example steps.
//
// From a list of footsteps given as danceplan steps (active foot, X, Z relative to the support
// foot, Rot in degrees, FORMATS.md) it animates a skeleton with the CMU joint names, hierarchy
// and channel layout: swing-foot paths (smooth, lifted), a pelvis path that carries the weight
// onto the stepping foot, knees by two-bone leg IK (duet/two_bone.h), the salsa hip motion
// (pelvis sway and tilt over the weighted leg, counter-rotated by the spine) and arms that
// swing against the feet. Because the model places the feet, the true contacts are known.
#pragma once

#include "contacts.h"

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
    double lift = 9;           // cm the swinging ankle rises at most
    int lead_in_beats = 1;     // standing still before the first step
    int lead_out_beats = 1;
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
// Diagonal, Pasito, TurnRight) with their step sizes and turns. (Partner moves are their
// mirror images, which the database adds by mirroring.)
std::vector<ProceduralClip> make_builtin_clips(const ProceduralOptions& options = {});

} // namespace duet::stepspace
