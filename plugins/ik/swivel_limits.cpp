// Feasible swivel intervals from Euler joint limits (swivel_limits.h).
#include "swivel_limits.h"

#include <algorithm>
#include <cmath>

namespace duet::ik {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSlack = 1e-12;  // rounding allowed at an interval's end

// A vector whose components are a cos psi + b sin psi + c each.
struct TrigVec {
    glm::dvec3 a{0.0}, b{0.0}, c{0.0};
};

TrigVec combine(double s, const TrigVec& x, double t, const TrigVec& y) {
    return {s * x.a + t * y.a, s * x.b + t * y.b, s * x.c + t * y.c};
}

Trig dot(const glm::dvec3& k, const TrigVec& x) {
    return {glm::dot(k, x.a), glm::dot(k, x.b), glm::dot(k, x.c)};
}

Trig scaled(double s, const Trig& x, double t, const Trig& y, double c) {
    return {s * x.a + t * y.a, s * x.b + t * y.b, s * x.c + t * y.c + c};
}

// The Euler-angle entries the limits need, as trig functions: m[row][col] of a local rotation.
struct Entries {
    Trig m00, m10, m20, m21, m22;
};

// Appends the constraints of one joint's limits.
void add_euler(SwivelConstraints& k, const EulerLimits& lim, const Entries& e) {
    if (!lim.on) return;
    double ylo = std::max(lim.y.lo, -kPi / 2), yhi = std::min(lim.y.hi, kPi / 2);
    if (ylo > -kPi / 2 || yhi < kPi / 2)  // -m20 = sin y in [sin lo, sin hi]
        k.items[k.count++] = {scaled(-1, e.m20, 0, e.m20, -std::sin(ylo)), scaled(1, e.m20, 0, e.m20, std::sin(yhi)), false};
    auto sector = [&](const AngleRange& r, const Trig& p, const Trig& q) {
        double width = r.hi - r.lo;
        if (width >= 2 * kPi) return;
        // left of the lo ray: cos(lo) q - sin(lo) p >= 0; right of the hi ray: sin(hi) p - cos(hi) q >= 0.
        Constraint c{scaled(std::cos(r.lo), q, -std::sin(r.lo), p, 0), scaled(std::sin(r.hi), p, -std::cos(r.hi), q, 0),
                     width > kPi};
        k.items[k.count++] = c;
    };
    sector(lim.x, e.m22, e.m21);
    sector(lim.z, e.m00, e.m10);
}

// A root of constraint function `fn` (2 * item + 0 for f, + 1 for g).
struct Root {
    double psi;
    int fn;
};

// Every root of every constraint function, in [-pi, pi), sorted. At most 4 per constraint.
struct Roots {
    Root r[4 * 6];
    int n = 0;
};

void add_roots(const Trig& t, int fn, Roots& out) {
    double r = std::sqrt(t.a * t.a + t.b * t.b);
    if (!(r > 1e-15)) return;
    double k = -t.c / r;
    if (k < -1 || k > 1) return;
    double phi = std::atan2(t.b, t.a), delta = std::acos(k);
    for (double x : {phi - delta, phi + delta}) {
        if (x < -kPi) x += 2 * kPi;  // phi in [-pi, pi], delta in [0, pi]
        if (x >= kPi) x -= 2 * kPi;
        out.r[out.n++] = {x, fn};
    }
}

Roots all_roots(const SwivelConstraints& k) {
    Roots out;
    for (int i = 0; i < k.count; ++i) {
        add_roots(k.items[i].f, 2 * i, out);
        add_roots(k.items[i].g, 2 * i + 1, out);
    }
    std::sort(out.r, out.r + out.n, [](const Root& a, const Root& b) { return a.psi < b.psi; });
    return out;
}

// Walks the circle once: the signs of all functions are evaluated on one arc, then each root
// flips its function's sign (a double root flips twice: no change). visit(lo, hi, feasible) gets
// every arc between consecutive roots, the arc through +-pi last (hi beyond pi).
template <class Visit>
void sweep(const SwivelConstraints& k, const Roots& roots, Visit&& visit) {
    int n = roots.n;
    double start_lo = roots.r[n - 1].psi, start_hi = roots.r[0].psi + 2 * kPi;
    double mid = 0.5 * (start_lo + start_hi);
    double cs = std::cos(mid), sn = std::sin(mid);
    bool sign[12] = {};
    for (int i = 0; i < k.count; ++i) {
        sign[2 * i] = k.items[i].f.at(cs, sn) >= 0;
        sign[2 * i + 1] = k.items[i].g.at(cs, sn) >= 0;
    }
    auto feasible = [&] {
        for (int i = 0; i < k.count; ++i) {
            bool f = sign[2 * i], g = sign[2 * i + 1];
            if (!(k.items[i].either ? f || g : f && g)) return false;
        }
        return true;
    };
    for (int i = 0; i + 1 < n; ++i) {
        sign[roots.r[i].fn] = !sign[roots.r[i].fn];
        visit(roots.r[i].psi, roots.r[i + 1].psi, feasible());
    }
    sign[roots.r[n - 1].fn] = !sign[roots.r[n - 1].fn];  // back on the starting arc
    visit(start_lo, start_hi, feasible());
}

// |a - b| around the circle, for angles within a few turns of each other (no libm call).
double circular_distance(double a, double b) {
    double d = std::abs(a - b);
    d -= 2 * kPi * std::floor(d / (2 * kPi));
    return std::min(d, 2 * kPi - d);
}

// Into (-pi, pi], for angles within a turn of it.
double wrap(double x) {
    if (x > kPi) x -= 2 * kPi;
    if (x <= -kPi) x += 2 * kPi;
    return x;
}

} // namespace

double SwivelConstraints::margin(double cs, double sn) const {
    double m = INFINITY;
    for (int i = 0; i < count; ++i) {
        double f = items[i].f.at(cs, sn), g = items[i].g.at(cs, sn);
        m = std::min(m, items[i].either ? std::max(f, g) : std::min(f, g));
    }
    return m;
}

double SwivelConstraints::margin(double psi) const {
    return margin(std::cos(psi), std::sin(psi));
}

SwivelConstraints swivel_constraints(const ArmLimits& limits, const SwivelCircle& c, const glm::dmat3& torso,
                                     bool has_hand_goal, const glm::dmat3& hand_goal) {
    // The upper arm frame's columns (arm.cpp upper_frame) as trig vectors.
    TrigVec x{c.sin_a * c.u, c.sin_a * c.v, c.cos_a * c.n};
    TrigVec y{-c.cos_a * c.u, -c.cos_a * c.v, c.sin_a * c.n};
    TrigVec z{-c.v, c.u, glm::dvec3(0.0)};
    SwivelConstraints k;
    if (limits.shoulder.on) {  // (torso^T U)[row r][col c] = torso[r] . U[c]
        add_euler(k, limits.shoulder,
                  {dot(torso[0], x), dot(torso[1], x), dot(torso[2], x), dot(torso[2], y), dot(torso[2], z)});
    }
    if (limits.wrist.on && has_hand_goal) {  // (F^T G)[row r][col c] = F[r] . G[c]
        TrigVec f0 = combine(c.cos_f, x, c.sin_f, y), f1 = combine(-c.sin_f, x, c.cos_f, y);
        const glm::dmat3& g = hand_goal;
        add_euler(k, limits.wrist, {dot(g[0], f0), dot(g[0], f1), dot(g[0], z), dot(g[1], z), dot(g[2], z)});
    }
    return k;
}

std::vector<Arc> feasible_arcs(const SwivelConstraints& k) {
    Roots roots = all_roots(k);
    std::vector<Arc> arcs;
    if (roots.n == 0) {
        if (k.margin(0.0) >= -kSlack) arcs.push_back({-kPi, kPi});
        return arcs;
    }
    sweep(k, roots, [&](double lo, double hi, bool ok) {
        if (!ok || hi - lo < 1e-15) return;
        if (!arcs.empty() && arcs.back().hi == lo) arcs.back().hi = hi;  // a root that changed nothing
        else arcs.push_back({lo, hi});
    });
    // The arc through +-pi (visited last) may continue the first one: join them.
    if (arcs.size() > 1 && arcs.back().hi == arcs.front().lo + 2 * kPi) {
        arcs.front().lo = arcs.back().lo - 2 * kPi;
        arcs.pop_back();
    }
    std::sort(arcs.begin(), arcs.end(), [](const Arc& a, const Arc& b) { return a.lo < b.lo; });
    if (arcs.size() == 1 && arcs[0].hi - arcs[0].lo >= 2 * kPi - 1e-15) arcs[0] = {-kPi, kPi};
    return arcs;
}

double nearest_feasible(const SwivelConstraints& k, double wanted, bool* feasible) {
    *feasible = true;
    if (k.count == 0 || k.margin(wanted) >= -kSlack) return wanted;
    Roots roots = all_roots(k);
    double best = wanted, best_dist = INFINITY;
    if (roots.n > 0) {
        sweep(k, roots, [&](double lo, double hi, bool ok) {
            if (!ok) return;
            for (double end : {lo, hi})
                if (double dist = circular_distance(end, wanted); dist < best_dist) best = end, best_dist = dist;
        });
    }
    if (best_dist < INFINITY) return wrap(best);
    // Nothing satisfies every limit: the least violation among the roots and arc midpoints.
    *feasible = false;
    double best_margin = k.margin(wanted);
    for (int i = 0; i < roots.n; ++i) {
        double lo = roots.r[i].psi, hi = i + 1 < roots.n ? roots.r[i + 1].psi : roots.r[0].psi + 2 * kPi;
        for (double c : {lo, 0.5 * (lo + hi)})
            if (double m = k.margin(c); m > best_margin) best = wrap(c), best_margin = m;
    }
    return best;
}

} // namespace duet::ik
