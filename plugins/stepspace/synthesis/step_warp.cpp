// Alignment and time warping of example steps (step_warp.h).
#include "step_warp.h"

#include "duet/error.h"
#include "duet/motion.h"

#include <cmath>

namespace duet::stepspace {

glm::dvec3 Rigid2D::apply(const glm::dvec3& p) const {
    // Yaw convention of duet/motion.h: direction (cos θ, -sin θ) in (x, z).
    const double c = std::cos(yaw), s = std::sin(yaw);
    return {p.x * c + p.z * s + tx, p.y, -p.x * s + p.z * c + tz};
}

FootPlacement Rigid2D::apply(const FootPlacement& p) const {
    const glm::dvec3 q = apply(glm::dvec3(p.x, 0, p.z));
    return {q.x, q.z, wrap_angle(p.yaw + yaw)};
}

glm::dquat Rigid2D::rotation() const { return glm::angleAxis(yaw, glm::dvec3(0, 1, 0)); }

Rigid2D fit_rigid_2d(const std::vector<glm::dvec2>& from, const std::vector<glm::dvec2>& to, const std::vector<double>& w) {
    if (from.size() != to.size() || from.size() != w.size()) throw Error("fit_rigid_2d: point lists of different sizes");
    double total = 0;
    glm::dvec2 pf(0.0), pt(0.0);
    for (size_t i = 0; i < w.size(); ++i) total += w[i], pf += w[i] * from[i], pt += w[i] * to[i];
    if (!(total > 0)) throw Error("fit_rigid_2d: no positive weight");
    pf /= total, pt /= total;
    double num = 0, den = 0;
    for (size_t i = 0; i < w.size(); ++i) {
        const glm::dvec2 p = from[i] - pf, q = to[i] - pt;
        num += w[i] * (q.x * p.y - q.y * p.x);
        den += w[i] * (q.x * p.x + q.y * p.y);
    }
    Rigid2D r;
    r.yaw = (num == 0 && den == 0) ? 0 : std::atan2(num, den);
    const glm::dvec3 moved = r.apply(glm::dvec3(pf.x, 0, pf.y));
    r.tx = pt.x - moved.x;
    r.tz = pt.y - moved.z;
    return r;
}

Rigid2D align_step(const FootPlacement& es, const FootPlacement& e0, const FootPlacement& e1, const FootPlacement& s,
                   const FootPlacement& f0, const FootPlacement& f1, double fit_weight) {
    auto ahead = [](const FootPlacement& p) {
        const glm::dvec3 d = direction_of_yaw(p.yaw);
        return glm::dvec2(p.x + kHeadingArm * d.x, p.z + kHeadingArm * d.z);
    };
    std::vector<glm::dvec2> from{{es.x, es.z}, ahead(es)}, to{{s.x, s.z}, ahead(s)};
    std::vector<double> w{1, 1};
    if (fit_weight > 0) {
        from.push_back({e0.x, e0.z}), to.push_back({f0.x, f0.z}), w.push_back(fit_weight);
        from.push_back({e1.x, e1.z}), to.push_back({f1.x, f1.z}), w.push_back(fit_weight);
    }
    return fit_rigid_2d(from, to, w);
}

double warp_time(const double p[4], const double e[4], double t, double max_stretch) {
    // Strictly before: at t == p[0] a step whose stance and swing have no length (the song's
    // first beat) has already touched down, and the segments below say so.
    if (t < p[0]) return e[0];
    if (t >= p[3]) return e[3];
    // Stance before: hold the example's first frame for what is beyond the stretch limit.
    if (t < p[1]) {
        const double d = e[1] - e[0], span = p[1] - p[0];
        const double used = std::min(span, max_stretch * d);
        if (used <= 0) return e[0];
        const double u = (t - (p[1] - used)) / used;
        return u <= 0 ? e[0] : e[0] + u * d;
    }
    if (t < p[2]) {
        const double span = p[2] - p[1];
        return span > 0 ? e[1] + (t - p[1]) / span * (e[2] - e[1]) : e[2];
    }
    // Stance after: play the example's stance, then hold its last frame.
    const double d = e[3] - e[2], span = p[3] - p[2];
    const double used = std::min(span, max_stretch * d);
    if (used <= 0) return e[2];
    const double u = (t - p[2]) / used;
    return u >= 1 ? e[3] : e[2] + u * d;
}

} // namespace duet::stepspace
