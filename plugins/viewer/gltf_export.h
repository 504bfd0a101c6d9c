// gltf_export.h: the duet as one glTF 2.0 binary (.glb) — each dancer its skeleton, its body
// (duet/body_mesh.h, the mesh the viewer draws) skinned on it in the dancer's colour, and one
// animation "duet" holding both motions. Written with tinygltf (Debian's libtinygltf-dev).
//
// The file (docs/gltf.md): metres, Y up, +Z forward as glTF wants (duet's world scaled by 0.01).
// Per dancer: a scene-root node "<name>" holding the joint nodes "<name>:<joint>" (the motion's
// joint names, prefixed so that the two skeletons' names stay apart) in the skeleton's order, the
// root at its rest offset; a scene-root node "<name> body" with the mesh "<name> body" and the
// skin "<name>" (its joints in skeleton order, inverse bind matrices of the rest pose); a
// material "<name>" of the colour. The
// animation samples every frame (LINEAR): a rotation channel per joint, a translation channel
// for the root (its offset plus the frame's root position). Same motions, same bytes.
#pragma once

#include "duet/motion.h"

#include <glm/glm.hpp>

#include <string>
#include <vector>

namespace duet::viewer {

struct GltfDancer {
    std::string name;                 // "leader", "partner": node, mesh and skin names
    const Motion* motion = nullptr;
    glm::vec3 colour{1.0f};           // linear RGB, the material's base colour
};

struct GltfSummary {
    size_t bytes = 0;
    int skins = 0;
    int joints = 0;        // over all skins
    int frames = 0;        // the longest motion's
    double seconds = 0;    // the animation's length (the longest motion's duration)
    int vertices = 0, triangles = 0;  // over all bodies
};

// The .glb bytes. `what` names the output in error messages (the path). Throws duet::Error for
// no dancers, a dancer without a motion, a motion without frames or joints.
std::string encode_glb(const std::vector<GltfDancer>& dancers, const std::string& what,
                       GltfSummary* summary = nullptr);

// Writes the .glb atomically to `path` (duet/files.h): never over an input, nothing half-written.
GltfSummary save_glb(const std::string& path, const std::vector<GltfDancer>& dancers);

} // namespace duet::viewer
