// The two-bone leg with the foot aligned to the floor (the solve behind "duet.ik.leg/1",
// documented step by step in duet/services/ik_leg.h). The positions come from libduet's
// duet::solve_two_bone (duet/two_bone.h), shared with stepspace's procedural steps.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <optional>

namespace duet::ik {

struct LegInput {
    glm::dvec3 hip{0.0}, knee{0.0}, ankle{0.0};     // current world positions
    glm::dquat parent{1, 0, 0, 0};                  // world orientation of the hip's parent
    glm::dquat hip_rot{1, 0, 0, 0}, knee_rot{1, 0, 0, 0}, ankle_rot{1, 0, 0, 0};  // current world
    glm::dvec3 target{0.0};                         // wanted ankle position
    std::optional<glm::dvec3> pole;                 // a point in front of the knee
    std::optional<glm::dvec3> toe;                  // the toe joint (straight-leg fallback of the pole)
    bool align_foot = false;
    glm::dvec3 floor_normal{0, 1, 0};
    glm::dvec3 foot_up_local{0, 1, 0};
};

struct LegResult {
    glm::dvec3 knee{0.0}, ankle{0.0};
    glm::dquat hip_rot{1, 0, 0, 0}, knee_rot{1, 0, 0, 0}, ankle_rot{1, 0, 0, 0};        // world
    glm::dquat hip_local{1, 0, 0, 0}, knee_local{1, 0, 0, 0}, ankle_local{1, 0, 0, 0};  // local
    bool reached = false;
};

// Throws duet::Error for zero-length bones or non-finite input.
LegResult solve_leg(const LegInput& in);

// The pole used when none is given: the current knee pushed out of the hip-ankle line by its
// own bend, plus a little of the toe direction so that a straight leg still bends forward.
glm::dvec3 default_pole(const LegInput& in);

} // namespace duet::ik
