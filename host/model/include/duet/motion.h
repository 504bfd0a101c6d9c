// duet/motion.h: a skeleton and its motion — the vocabulary of stepspace, ik and viewer.
//
// Conventions (those of the CMU BVH conversions duet reads; docs/formats.md):
//  - World: right-handed, Y up, centimetres, seconds.
//  - A joint's local rotation is relative to its parent; offsets are in the parent's frame.
//    World orientation = parent world orientation * local rotation;
//    world position    = parent world position + parent world orientation * offset.
//    The root's world position = its offset + the frame's root position (BVH semantics).
//  - Rotations are unit quaternions (glm::dquat, w first in its constructor). A BVH
//    channel list "Zrotation Yrotation Xrotation" gives local R = Rz * Ry * Rx (column vectors).
//  - Frames are sampled every frame_time seconds; frame f is at time f * frame_time.
//  - Yaw (heading about +Y) in radians, counter-clockwise seen from above is positive; a yaw
//    of θ points +X to (cos θ, 0, -sin θ). See yaw_of() / direction_of_yaw().
//
// Data plus forward kinematics only; readers, writers and algorithms live in the plug-ins.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace duet {

// One BVH channel. Position channels are supported on the root only.
enum class Channel : uint8_t { Xposition, Yposition, Zposition, Xrotation, Yrotation, Zrotation };

// "Xposition", ... as BVH spells them.
const char* channel_name(Channel c);

struct Joint {
    std::string name;
    int parent = -1;                 // index into Skeleton::joints; -1 for the root
    glm::dvec3 offset{0.0};          // from the parent joint, in the parent's frame (cm)
    std::vector<Channel> channels;   // BVH channel order (what a file stores, in this order)
    bool has_end_site = false;       // a BVH "End Site" hangs below this joint
    glm::dvec3 end_site{0.0};        // its offset in this joint's frame
};

struct Skeleton {
    // Parents always come before their children (BVH order); joints[0] is the root.
    std::vector<Joint> joints;

    int size() const { return int(joints.size()); }
    // Index of the joint with this exact name, or -1.
    int find(std::string_view name) const;
    // Index of the joint, or throws duet::Error naming it and the closest known name.
    int index(std::string_view name) const;
    std::vector<std::string> names() const;
    // Total number of channels per frame (the width of a BVH frame row).
    int channel_count() const;
};

// A pose in local terms: what one frame stores.
struct LocalPose {
    glm::dvec3 root{0.0};               // root position channels (cm)
    std::vector<glm::dquat> rotations;  // one local rotation per joint
};

// A pose in world terms: the result of forward kinematics.
struct WorldPose {
    std::vector<glm::dvec3> positions;     // world position of each joint (cm)
    std::vector<glm::dquat> orientations;  // world orientation of each joint
};

struct Motion {
    Skeleton skeleton;
    double frame_time = 1.0 / 60.0;        // seconds between frames
    std::vector<glm::dvec3> root_positions;  // per frame: the root position channels (cm)
    // Frame-major: rotations[f * joints + j] is joint j's local rotation in frame f.
    std::vector<glm::dquat> rotations;
    std::string source;                    // where it came from ("" when made in memory)
    bool tpose_first_frame = false;        // frame 0 was detected as a T-pose (kept, reported)

    int frames() const { return int(root_positions.size()); }
    double fps() const { return frame_time > 0 ? 1.0 / frame_time : 0.0; }
    // Time of the last frame: (frames - 1) * frame_time.
    double duration() const { return frames() > 1 ? (frames() - 1) * frame_time : 0.0; }

    // Sets the frame count; new frames hold the identity rotation and a zero root.
    void resize(int frames);
    const glm::dquat& rotation(int frame, int joint) const { return rotations[size_t(frame) * joints() + joint]; }
    glm::dquat& rotation(int frame, int joint) { return rotations[size_t(frame) * joints() + joint]; }
    int joints() const { return skeleton.size(); }

    // The stored pose of one frame (clamped to [0, frames-1]).
    LocalPose local_pose(int frame) const;
    // The pose at any time: root lerped, joints slerped (shortest arc) between the two
    // neighbouring frames; clamped to the first and last frame outside [0, duration()].
    LocalPose local_pose(double time) const;
    // Forward kinematics of the pose at frame / time.
    WorldPose world_pose(int frame) const;
    WorldPose world_pose(double time) const;
};

// Forward kinematics of a local pose on a skeleton.
WorldPose forward_kinematics(const Skeleton& skeleton, const LocalPose& pose);
// The world position of joint j's End Site (the joint's own position when it has none).
glm::dvec3 end_site_position(const Skeleton& skeleton, const WorldPose& pose, int joint);

// Yaw (radians, see the conventions above) of a horizontal direction; 0 for a vertical one.
double yaw_of(const glm::dvec3& direction);
// The unit horizontal direction of a yaw: (cos θ, 0, -sin θ).
glm::dvec3 direction_of_yaw(double yaw);
// Wraps an angle into (-π, π].
double wrap_angle(double radians);

// Spherical interpolation along the shorter arc (q and -q are the same rotation), normalized.
glm::dquat slerp_short(glm::dquat a, glm::dquat b, double t);
// The Hermite smoothstep 3u² - 2u³ of u clamped to [0, 1]: the ease of every blend and swing.
inline double smoothstep(double u) {
    u = u < 0 ? 0 : u > 1 ? 1 : u;
    return u * u * (3 - 2 * u);
}

} // namespace duet
