// duet/body_mesh.h: the dancers' body — one smooth skinned mesh made from a skeleton, the one the
// viewer and the video draw and the glTF export carries.
//
// The body is the capsules of the skeleton's bones (radius by joint name, bone_radius) blended
// into one surface: the smooth union (polynomial smooth minimum) of their distance fields,
// polygonized at rest by surface nets on a regular grid, vertices projected onto the surface.
// Each vertex is skinned to at most four joints with smooth weights that fall off with the
// distance to each nearby bone's capsule (only bones of the nearest bone's joint, its parent and
// its children, so that a thigh never pulls at the other thigh). Rest pose = every local rotation
// identity (duet/motion.h), the root at its offset: the bind pose of linear blend skinning.
// Deterministic: the same skeleton gives the same mesh, bit for bit.
#pragma once

#include "duet/motion.h"

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

namespace duet {

// The radius (cm) of the bone that leaves a joint of this name (CMU names; 4 cm otherwise).
float bone_radius(std::string_view joint_name);

struct BodyMeshOptions {
    double cell = 1.5;    // cm: the grid spacing of the polygonization
    double blend = 3.0;   // cm: the smooth union's reach (how far limbs round into each other)
    double falloff = 3.0; // cm: how fast a bone's skin weight fades away from its capsule
};

struct BodyMesh {
    // The vertices at rest, in world cm, with their normals (unit, outwards).
    std::vector<glm::vec3> positions, normals;
    // Triangles, counter-clockwise seen from outside.
    std::vector<uint32_t> indices;
    // Per vertex: the skeleton's joint indices that move it, and their weights (sum 1, largest
    // first; unused entries have joint 0 and weight 0).
    std::vector<std::array<uint16_t, 4>> joints;
    std::vector<glm::vec4> weights;
    // Each joint's world position at rest (the inverse bind matrix is the translation by minus it).
    std::vector<glm::dvec3> rest_joints;

    int vertices() const { return int(positions.size()); }
    int triangles() const { return int(indices.size() / 3); }
};

// The body of a skeleton. Throws duet::Error for a skeleton without joints.
BodyMesh make_body_mesh(const Skeleton& skeleton, const BodyMeshOptions& options = {});

// Whether two skeletons give the same body (same joints, hierarchy, offsets and End Sites): the
// partners usually share theirs, and with it one mesh.
bool same_body(const Skeleton& a, const Skeleton& b);

// The body posed (linear blend skinning): positions and normals in world cm.
void pose_body(const BodyMesh& body, const WorldPose& pose, std::vector<glm::vec3>& positions,
               std::vector<glm::vec3>& normals);

} // namespace duet
