// duet/two_bone.h: the analytic two-bone (hip-knee-ankle, shoulder-elbow-wrist) IK solve.
//
// Given the root of the chain, the lengths of the two bones, a target for the end and a pole
// point that picks the bending plane, it returns where the middle joint goes. Pure geometry in
// world space; turning positions into joint rotations is aim_rotation()'s job.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <optional>

namespace duet {

struct TwoBoneResult {
    glm::dvec3 middle{0.0};  // knee / elbow
    glm::dvec3 end{0.0};     // the reached end: the target, or the nearest reachable point
    bool reached = false;    // false when the target was out of reach (clamped)
};

// root: hip; l1, l2 > 0: bone lengths; target: wanted ankle; pole: a point the knee bends
// toward (any point off the root-target line). The reach is clamped to [|l1-l2|, l1+l2]
// (times 0.99999 at the outer end, so the knee never locks straight into a singular plane).
TwoBoneResult solve_two_bone(const glm::dvec3& root, double l1, double l2, const glm::dvec3& target,
                             const glm::dvec3& pole);

// The shortest rotation taking direction `from` to direction `to` (neither needs unit length).
glm::dquat aim_rotation(const glm::dvec3& from, const glm::dvec3& to);

// The world orientations of the two bones after a solve: each turned by the shortest arc that
// carries its current direction onto the solved one (so the limb keeps the animation's twist).
// upper_bone, lower_bone: the current bone vectors (middle - root, end - middle); upper,
// lower: their current world orientations; root: where the chain starts now.
struct TwoBoneAim {
    glm::dquat upper{1, 0, 0, 0}, lower{1, 0, 0, 0};
};
TwoBoneAim aim_two_bone(const glm::dvec3& upper_bone, const glm::dvec3& lower_bone, const glm::dquat& upper,
                        const glm::dquat& lower, const glm::dvec3& root, const TwoBoneResult& solved);

// A whole leg (hip - knee - ankle) toward an ankle target: the two-bone solve with the bone
// lengths of the current pose, aim_two_bone, and the foot kept in its world orientation (or
// turned so that its up axis is the floor normal). What stepspace's leg planting does per frame
// and what ik.solve_leg offers scripts.
struct LegInput {
    glm::dvec3 hip{0.0}, knee{0.0}, ankle{0.0};     // current world positions
    glm::dquat parent{1, 0, 0, 0};                  // world orientation of the hip's parent
    glm::dquat hip_rot{1, 0, 0, 0}, knee_rot{1, 0, 0, 0}, ankle_rot{1, 0, 0, 0};  // current world
    glm::dvec3 target{0.0};                         // wanted ankle position
    std::optional<glm::dvec3> pole;                 // a point in front of the knee
    std::optional<glm::dvec3> toe;                  // the toe joint (straight-leg fallback of the pole)
    bool align_foot = false;                        // turn the foot's up axis onto floor_normal
    glm::dvec3 floor_normal{0, 1, 0};
    glm::dvec3 foot_up_local{0, 1, 0};              // the foot's up axis in the ankle joint's frame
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

} // namespace duet
