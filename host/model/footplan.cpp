// Footprints relative to a support foot (duet/footplan.h).
#include "duet/footplan.h"

#include "duet/motion.h"

#include <cmath>

namespace duet {

FootPlacement relative_to(const FootPlacement& s, const FootPlacement& p) {
    // Forward (cos θ, -sin θ) and right (sin θ, cos θ) of the support in (x, z).
    const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
    const double dx = p.x - s.x, dz = p.z - s.z;
    return {dx * c - dz * sn, dx * sn + dz * c, wrap_angle(p.yaw - s.yaw)};
}

FootPlacement from_relative(const FootPlacement& s, const FootPlacement& l) {
    const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
    return {s.x + l.x * c + l.z * sn, s.z - l.x * sn + l.z * c, wrap_angle(s.yaw + l.yaw)};
}

} // namespace duet
