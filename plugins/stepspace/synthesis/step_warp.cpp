// Alignment and time warping of example steps (step_warp.h).
#include "step_warp.h"

#include "duet/error.h"
#include "duet/motion.h"

#include <algorithm>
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

TimeWarp::TimeWarp(const double p[4], const double ex[4], double max_stretch, double max_squeeze) {
    // Stances too long for the plan even at max_squeeze lose their far ends.
    const double e[4] = {std::max(ex[0], ex[1] - max_squeeze * (p[1] - p[0])), ex[1], ex[2],
                         std::min(ex[3], ex[2] + max_squeeze * (p[3] - p[2]))};
    auto knot = [&](double pt, double et) {
        if (!p_.empty() && pt <= p_.back() + 1e-12) {  // a segment of no length: the later knot wins
            e_.back() = std::max(e_.back(), et);
            return;
        }
        p_.push_back(pt), e_.push_back(et);
    };
    knot(p[0], e[0]);
    // Stance before: hold the example's first frame for what is beyond the stretch limit.
    const double before = std::min(p[1] - p[0], max_stretch * (e[1] - e[0]));
    if (before < p[1] - p[0]) knot(p[1] - std::max(before, 0.0), e[0]);
    knot(p[1], e[1]);
    knot(p[2], e[2]);
    // Stance after: play the example's stance, then hold its last frame.
    const double after = std::min(p[3] - p[2], max_stretch * (e[3] - e[2]));
    if (after < p[3] - p[2]) knot(p[2] + std::max(after, 0.0), e[3]);
    knot(p[3], e[3]);
    const size_t n = p_.size();
    m_.assign(n, 0.0);
    if (n < 2) return;
    std::vector<double> h(n - 1), d(n - 1);
    for (size_t k = 0; k + 1 < n; ++k) h[k] = p_[k + 1] - p_[k], d[k] = (e_[k + 1] - e_[k]) / h[k];
    m_[0] = d[0], m_[n - 1] = d[n - 2];
    for (size_t k = 1; k + 1 < n; ++k) {
        if (!(d[k - 1] > 0 && d[k] > 0)) continue;  // a hold, or the end of one: rate 0 there
        const double w1 = 2 * h[k] + h[k - 1], w2 = h[k] + 2 * h[k - 1];
        m_[k] = (w1 + w2) / (w1 / d[k - 1] + w2 / d[k]);
    }
}

double TimeWarp::at(double t) const {
    if (p_.empty()) return 0;
    // Strictly before: at t == p[0] a step whose stance and swing have no length (the song's
    // first beat) has already touched down, and the knots say so.
    if (t < p_.front()) return e_.front();
    if (t >= p_.back()) return e_.back();
    const size_t k = size_t(std::upper_bound(p_.begin(), p_.end(), t) - p_.begin()) - 1;
    const double h = p_[k + 1] - p_[k], u = (t - p_[k]) / h;
    const double u2 = u * u, u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * e_[k] + (u3 - 2 * u2 + u) * h * m_[k] + (-2 * u3 + 3 * u2) * e_[k + 1] + (u3 - u2) * h * m_[k + 1];
}

double TimeWarp::extrapolated(double t) const {
    if (p_.empty()) return 0;
    if (t < p_.front()) return e_.front() + m_.front() * (t - p_.front());
    if (t >= p_.back()) return e_.back() + m_.back() * (t - p_.back());
    return at(t);
}

double TimeWarp::rate(double t) const {
    if (p_.size() < 2) return 0;
    if (t < p_.front()) return m_.front();
    if (t >= p_.back()) return m_.back();
    const size_t k = size_t(std::upper_bound(p_.begin(), p_.end(), t) - p_.begin()) - 1;
    const double h = p_[k + 1] - p_[k], u = (t - p_[k]) / h;
    const double u2 = u * u;
    return ((6 * u2 - 6 * u) * e_[k] + (3 * u2 - 4 * u + 1) * h * m_[k] + (-6 * u2 + 6 * u) * e_[k + 1] + (3 * u2 - 2 * u) * h * m_[k + 1]) / h;
}

double warp_time(const double p[4], const double e[4], double t, double max_stretch) {
    return TimeWarp(p, e, max_stretch).at(t);
}

} // namespace duet::stepspace
