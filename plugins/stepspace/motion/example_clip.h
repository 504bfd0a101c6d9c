// example_clip.h: a database clip ready to be sampled by synthesis — on the output skeleton,
// optionally mirrored left-right.
//
// Mirroring reflects the clip in the vertical plane through the origin across the skeleton's
// lateral axis (the rest pose's right-to-left hip line) and swaps the Left/Right (L/R) joints:
// a reflection M conjugates each rotation, (w, v) -> (w, 2(n.v)n - v), positions p -> p - 2(n.p)n.
// This is exact for a symmetric skeleton; for a slightly asymmetric one (real captures) the
// left leg keeps its own bone lengths, and leg IK plants the feet anyway.
#pragma once

#include "step_database.h"

#include "duet/motion.h"

#include <memory>
#include <vector>

namespace duet::stepspace {

class ExampleClip {
public:
    // `output`: the skeleton poses are produced for; joints are matched by name (a joint the
    // clip lacks keeps the identity rotation).
    ExampleClip(std::shared_ptr<const Motion> motion, const Skeleton& output);

    const Motion& motion() const { return *motion_; }
    // The pose at `time` seconds of the clip, in the output skeleton's joint order.
    void sample(double time, bool mirrored, LocalPose& out) const;
    // The frame from which `foot` of the unmirrored clip is at rest (ankle and toe within
    // 0.05 cm of where they stand once still), near a detected touch-down `frame`: at most
    // `max_back` frames before it or `max_forward` after. Footstep detection, a central
    // difference of horizontal speeds, can place a touch-down a frame after the foot stopped,
    // or frames before it (a foot that has nearly stopped moving forward but is still 2 cm up
    // and coming down: the built-in mambo's back step, detected two frames early); noisy
    // captures, never at rest, are left as detected.
    int rest_onset(int frame, Foot foot, int max_back = 3, int max_forward = 3) const;
    // A world floor placement of the unmirrored clip, mirrored when asked.
    FootPlacement placement(const FootPlacement& p, bool mirrored) const;

private:
    std::shared_ptr<const Motion> motion_;
    std::vector<int> source_;         // per output joint: the clip joint, -1 if none
    std::vector<int> mirror_source_;  // per output joint: the clip joint of its mirror partner
    glm::dvec3 lateral_{1, 0, 0};     // unit horizontal normal of the mirror plane
    glm::dvec3 root_offset_{0.0};
    mutable LocalPose scratch_;
};

// The name of a joint's left-right partner ("LeftFoot" <-> "RightFoot", "LThumb" <-> "RThumb"),
// or the name itself for a middle joint.
std::string mirror_name(const std::string& name);

} // namespace duet::stepspace
