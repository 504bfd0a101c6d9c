// duet/two_bone.h: the analytic two-bone (hip-knee-ankle, shoulder-elbow-wrist) IK solve.
//
// Given the root of the chain, the lengths of the two bones, a target for the end and a pole
// point that picks the bending plane, it returns where the middle joint goes. Pure geometry in
// world space; turning positions into joint rotations is aim_rotation()'s job.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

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

} // namespace duet
