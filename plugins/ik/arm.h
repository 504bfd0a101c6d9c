// The analytic 7-DOF human arm (Tolani, Goswami, Badler 2000): shoulder 3, elbow 1, wrist 3.
//
// Geometry, with S the shoulder, T the target, d = |T - S|, n = (T - S)/d:
//  - the elbow flexion (0 = straight) depends on d alone (law of cosines);
//  - the elbow lies on the swivel circle: centre S + L1 cos(a) n, radius L1 sin(a), normal n,
//    a = the shoulder's angle in the triangle (L1, L2, d);
//  - the swivel angle psi places it: elbow(psi) = centre + r (cos psi u + sin psi v), with
//    u = the reference axis made perpendicular to n and v = n x u. psi = 0 puts the elbow
//    toward the reference axis (down by default: the relaxed elbow).
// Every rotation of the solution is A cos psi + B sin psi + C for constant A, B, C, which is what
// turns joint limits into intervals of psi (swivel_limits.h).
//
// Frames. The upper arm frame (`upper`, world) has columns: X along the upper arm, Y toward the
// side the forearm bends to, Z the elbow hinge. Rest (identity in the torso frame) = arm along the
// torso's X, hinge along its Z. The forearm frame is upper * Rz(flexion). The hand's local rotation
// is forearm^T * hand_goal. Triangle quantities come from Kahan's stable area formula and
// the perpendiculars from cross products, so nearly straight arms keep full precision.
#pragma once

#include <glm/glm.hpp>

#include <numbers>

namespace duet::ik {

// A range of one Euler angle, radians; [-pi, pi] (or wider) for the outer angles means free.
struct AngleRange {
    double lo = -std::numbers::pi;
    double hi = std::numbers::pi;
};

// Limits on R = Rz(z) * Ry(y) * Rx(x) (the BVH "Zrotation Yrotation Xrotation" order);
// y is taken in [-pi/2, pi/2].
struct EulerLimits {
    bool on = false;
    AngleRange z, y{-std::numbers::pi / 2, std::numbers::pi / 2}, x;
};

struct ArmLimits {
    EulerLimits shoulder;   // on torso^T * upper
    double elbow_min = 0;   // flexion range, radians, within [0, pi]
    double elbow_max = std::numbers::pi;
    EulerLimits wrist;      // on forearm^T * hand_goal (needs a hand goal)
};

enum class SwivelFrom { Angle, Elbow, Pole };

struct ArmProblem {
    glm::dvec3 shoulder{0.0};
    glm::dvec3 target{0.0};
    double upper = 1;                     // L1 > 0
    double lower = 1;                     // L2 > 0
    glm::dmat3 torso{1.0};                // columns: the frame the shoulder's rest and limits use
    glm::dvec3 ref_axis{0, -1, 0};        // psi = 0 direction (projected on the circle's plane)
    glm::dvec3 ref_fallback{0, 0, 1};     // used when the target lies along ref_axis
    SwivelFrom swivel_from = SwivelFrom::Angle;
    double swivel = 0;                    // the angle (Angle), and the fallback of Elbow / Pole
    glm::dvec3 swivel_point{0.0};         // the animated elbow (Elbow) or the pole (Pole), world
    bool has_hand_goal = false;
    glm::dmat3 hand_goal{1.0};            // wanted world orientation of the hand
    const ArmLimits* limits = nullptr;    // nullptr: no limits
    double max_stretch = 1;               // > 1 lets both bones stretch up to this factor
};

// The swivel circle of one geometry (after the reach was clamped).
struct SwivelCircle {
    glm::dvec3 n{0.0}, u{0.0}, v{0.0};    // normal (shoulder -> target) and the in-plane basis
    double d = 0;                         // shoulder-wrist distance actually used
    double cos_a = 1, sin_a = 0;          // the shoulder's triangle angle
    double cos_f = 1, sin_f = 0;          // the elbow flexion
    double upper = 1, lower = 1;          // the bone lengths used (stretched or not)
    glm::dvec3 center(const glm::dvec3& shoulder) const { return shoulder + upper * cos_a * n; }
    double radius() const { return upper * sin_a; }
};

struct ArmPose {
    glm::dvec3 elbow{0.0}, wrist{0.0};    // world positions (wrist = the reached point)
    glm::dmat3 upper{1.0};                // world upper arm frame
    glm::dmat3 forearm{1.0};              // upper * Rz(flexion)
    glm::dmat3 shoulder_local{1.0};       // torso^T * upper
    glm::dmat3 wrist_local{1.0};          // forearm^T * hand_goal (identity without a goal)
    double flexion = 0;                   // radians, 0 = straight
    double swivel = 0;                    // the angle used
    double wanted_swivel = 0;             // before limits
    double stretch = 1;                   // factor applied to both bones
    bool reached = false;                 // the target itself was reached
    bool swivel_clamped = false;          // limits moved psi
    bool feasible = true;                 // some psi satisfies every limit
};

// The circle for `p`: the reach clamped to what the bones (and elbow limits, stretch) allow.
SwivelCircle swivel_circle(const ArmProblem& p);
// The swivel angle of a world point (an elbow, a pole); `fallback` when it lies on the axis.
double swivel_of(const SwivelCircle& c, const glm::dvec3& shoulder, const glm::dvec3& point, double fallback);
// The elbow at angle psi.
glm::dvec3 elbow_at(const SwivelCircle& c, const glm::dvec3& shoulder, double psi);
// The upper arm frame at angle psi (see the frames above).
glm::dmat3 upper_frame(const SwivelCircle& c, double psi);
// The full solve: reach, swivel (wanted, then limited), rotations.
ArmPose solve_arm(const ArmProblem& p);

// Euler angles (z, y, x) of R = Rz Ry Rx.
glm::dvec3 euler_zyx(const glm::dmat3& r);
glm::dmat3 from_euler_zyx(const glm::dvec3& zyx);

} // namespace duet::ik
