// mannequin.cpp: the in-memory test figure, on the built-in skeleton.
#include "mannequin.h"

#include "duet/builtin_skeleton.h"
#include "duet/two_bone.h"

#include <cmath>
#include <numbers>

namespace duet::viewer {

Motion mannequin_motion(double x, double z, double yaw, double seconds, double fps, double period) {
    Motion m;
    m.skeleton = builtin_skeleton();
    m.frame_time = 1.0 / fps;
    m.resize(int(std::floor(seconds * fps + 1e-9)) + 1);
    const Skeleton& sk = m.skeleton;
    const int arm[2] = {sk.index("LeftArm"), sk.index("RightArm")};
    const int fore[2] = {sk.index("LeftForeArm"), sk.index("RightForeArm")};
    const glm::dvec3 up(0, 1, 0);
    for (int f = 0; f < m.frames(); ++f) {
        const double t = f * m.frame_time;
        const double phase = period > 0 ? std::sin(2 * std::numbers::pi * t / period) : 0.0;
        m.root_positions[size_t(f)] = {x, builtin::kStandingHips - 1 + 1.5 * phase, z};
        // The rest pose faces +Z: a turn of yaw + 90 degrees faces direction_of_yaw(yaw).
        m.rotation(f, 0) = glm::angleAxis(yaw + std::numbers::pi / 2 + 0.08 * phase, up);
        for (int s = 0; s < 2; ++s) {
            const double side = s == 0 ? 1 : -1;  // the rest arm points to +X (left) or -X (right)
            // In the body's rest frame (+Z forward): the upper arm down and forward, the forearm
            // forward, towards a partner.
            const glm::dvec3 rest(side, 0, 0);
            const glm::dquat upper = aim_rotation(rest, glm::dvec3(side * 0.3, -0.75 - 0.1 * phase, 0.6));
            const glm::dquat lower_world = aim_rotation(upper * rest, glm::dvec3(side * 0.15, -0.2, 1.0)) * upper;
            m.rotation(f, arm[s]) = upper;
            m.rotation(f, fore[s]) = glm::normalize(glm::inverse(upper) * lower_world);
        }
    }
    return m;
}

} // namespace duet::viewer
