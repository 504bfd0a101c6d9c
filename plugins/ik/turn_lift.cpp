// Turns under the arm (turn_lift.h).
#include "turn_lift.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace duet::ik {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTurnWindow = 0.5;         // s: the heading change that says "turning" is taken over this
constexpr double kTurnFrom = kPi / 3;       // heading change over the window where a turn starts to count

// v widened (`grow`: every value spreads to its neighbours, falling by `step` a frame) or
// narrowed (every value is at most its neighbours' plus `step`), both ways in time.
void spread(std::vector<double>& v, double step, bool grow) {
    auto pass = [&](size_t f, size_t from) {
        v[f] = grow ? std::max(v[f], v[from] - step) : std::min(v[f], v[from] + step);
    };
    for (size_t f = 1; f < v.size(); ++f) pass(f, f - 1);
    for (size_t f = v.size(); f-- > 1;) pass(f - 1, f);
}

} // namespace

std::vector<double> turn_weights(const Motion& m) {
    const int n = m.frames();
    std::vector<double> heading(size_t(std::max(n, 0)));
    double unwrapped = 0, last = 0;
    // One axis of the hips for the whole motion: the more level one in the first frame.
    glm::dvec3 axis(1, 0, 0);
    if (n > 0) {
        glm::dvec3 x = m.rotation(0, 0) * glm::dvec3(1, 0, 0), z = m.rotation(0, 0) * glm::dvec3(0, 0, 1);
        if (std::hypot(z.x, z.z) > std::hypot(x.x, x.z)) axis = {0, 0, 1};
    }
    for (int f = 0; f < n; ++f) {
        glm::dvec3 d = m.rotation(f, 0) * axis;
        double yaw = std::atan2(-d.z, d.x);
        unwrapped = f == 0 ? yaw : unwrapped + wrap_angle(yaw - last);
        last = yaw;
        heading[size_t(f)] = unwrapped;
    }
    std::vector<double> w(heading.size(), 0.0);
    const int k = std::max(1, int(std::lround(kTurnWindow / 2 / m.frame_time)));
    for (int f = 0; f < n; ++f) {
        double change = std::abs(heading[size_t(std::min(n - 1, f + k))] - heading[size_t(std::max(0, f - k))]);
        w[size_t(f)] = smoothstep((change - kTurnFrom) / kTurnFrom);
    }
    return w;
}

std::vector<double> turn_lift(const std::vector<double>& turning, const std::vector<double>& held, double frame_time,
                              double ramp, double settle) {
    const size_t n = std::min(turning.size(), held.size());
    const double step = ramp > 0 ? frame_time / ramp : 1.0;
    std::vector<double> early(turning.begin(), turning.begin() + std::ptrdiff_t(n)), inside(n);
    for (size_t f = 0; f < n; ++f) inside[f] = held[f] >= 1 ? 1.0 : 0.0;
    spread(early, step, true);  // up before the turn, down after it
    // 0 where the hold is blended in or out and `settle` either side of that, then up over `ramp`.
    const double span = ramp + settle;
    spread(inside, span > 0 ? frame_time / span : 1.0, false);
    std::vector<double> lift(n);
    for (size_t f = 0; f < n; ++f) {
        const double room = ramp > 0 ? (inside[f] * span - settle) / ramp : (inside[f] * span > settle ? 1.0 : 0.0);
        lift[f] = smoothstep(std::min(early[f], std::clamp(room, 0.0, 1.0)));
    }
    return lift;
}

glm::dvec3 lifted_contact(const glm::dvec3& contact, const glm::dvec3& over, double lift) {
    const double up = smoothstep(2 * lift), across = smoothstep(2 * lift - 1);
    glm::dvec3 r = contact + across * glm::dvec3(over.x - contact.x, 0, over.z - contact.z);
    r.y = contact.y + up * std::max(0.0, over.y - contact.y);
    return r;
}

glm::dvec3 LiftFollower::follow(const glm::dvec3& wanted, int f, double dt) {
    if (frame != f - 1) {
        x = wanted, v = glm::dvec3(0.0);
    } else {  // semi-implicit Euler: stable for omega dt < 2
        v += dt * (omega * omega * (wanted - x) - 2 * omega * v);
        x += dt * v;
    }
    frame = f;
    return x;
}

} // namespace duet::ik
