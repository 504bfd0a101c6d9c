// Arms clear of the bodies (issue 16: no arm segment within 5 cm of the other dancer's head or
// trunk): the geometry of the push that keeps a forearm out of a body part.
//
// A body part is a capsule (a segment and a radius: a trunk about hips -> neck, a head as a
// ball). A forearm (elbow -> wrist) coming within `keep` of its surface has its wrist pushed
// straight out from the capsule's axis, softly: the push grows as the square of the intrusion
// over the first `soft` cm (so a push starts with no jump and no kink), then one for one, so
// the forearm ends `keep - soft / 2` from the surface at least. The wrist moves by the
// intrusion over the share of the forearm out to its nearest point (at most twice), so that
// point, not the wrist, clears the body. The elbow is pushed the same way (point_push), and the
// arm's swivel follows the pushed elbow: a swivel limit would cut its arc out at once (an arc
// that opens as the square root of its depth) and move the elbow by its half-width in a frame.
#pragma once

#include <glm/glm.hpp>

namespace duet::ik {

struct Capsule {
    glm::dvec3 a{0.0}, b{0.0};  // the axis (a == b: a ball)
    double radius = 0;
};

// Parameters s, t in [0, 1] of the closest points p0 + s (p1 - p0) and q0 + t (q1 - q0) of two
// segments.
glm::dvec2 closest_params(const glm::dvec3& p0, const glm::dvec3& p1, const glm::dvec3& q0, const glm::dvec3& q1);

// How far segment [p0, p1] is from the capsule's surface (negative: inside).
double capsule_distance(const glm::dvec3& p0, const glm::dvec3& p1, const Capsule& c);

// The wrist's push keeping forearm elbow -> wrist `keep` from the capsule's surface (0 when it
// is further), soft over the first `soft` cm of intrusion. `away` is the direction used when
// the forearm crosses the capsule's axis (no side to push to).
glm::dvec3 wrist_push(const glm::dvec3& elbow, const glm::dvec3& wrist, const Capsule& c, double keep, double soft,
                      const glm::dvec3& away);

// The push keeping point x `keep` from the capsule's surface, as wrist_push's (no share).
glm::dvec3 point_push(const glm::dvec3& x, const Capsule& c, double keep, double soft, const glm::dvec3& away);

// v shortened smoothly to at most `most` (most tanh(|v| / most)): a deep intrusion is pushed
// part of the way, and the push never jumps.
glm::dvec3 soft_cap(const glm::dvec3& v, double most);

// The soft ramp: 0 for x <= 0, x^2 / (2 soft) up to soft, x - soft / 2 beyond.
double soft_ramp(double x, double soft);

} // namespace duet::ik
