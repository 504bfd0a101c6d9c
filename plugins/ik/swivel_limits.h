// Joint limits as feasible intervals of the swivel angle (Tolani et al. 2000, section 4).
//
// Every entry of the shoulder's and the wrist's local rotation is a cos psi + b sin psi + c.
// Each Euler limit becomes one or two such functions that must be >= 0:
//  - the middle angle y = asin(-m20): -m20 >= sin(lo) and m20 >= -sin(hi);
//  - an outer angle = atan2(q, p) (x: (m22, m21), z: (m00, m10)), in [lo, hi]: the point (p, q)
//    lies left of the lo ray and right of the hi ray; for a range wider than pi the sector is
//    convex only in its complement, so either test suffices.
// Their roots cut the circle into arcs on which feasibility is constant: one evaluation on one arc,
// then each root flips the sign of its function, gives every arc's feasibility. The wanted psi is tested first (the usual case costs one pass).
#pragma once

#include "arm.h"

#include <vector>

namespace duet::ik {

// a cos psi + b sin psi + c.
struct Trig {
    double a = 0, b = 0, c = 0;
    double at(double cs, double sn) const { return a * cs + b * sn + c; }
};

// Feasible iff f >= 0 && g >= 0 (either == false) or f >= 0 || g >= 0 (either == true).
struct Constraint {
    Trig f, g;
    bool either = false;
};

// An arc of the circle, lo <= hi (hi may exceed pi for an arc through +-pi).
struct Arc {
    double lo = 0, hi = 0;
};

// Up to 12 constraints: shoulder and wrist, three angles each.
struct SwivelConstraints {
    Constraint items[6];
    int count = 0;
    // Smallest constraint value at psi (>= 0 means feasible, up to rounding).
    double margin(double psi) const;
    double margin(double cs, double sn) const;
};

// The constraints of `limits` for circle `c` (flexion known). hand_goal is used when the wrist
// is limited.
SwivelConstraints swivel_constraints(const ArmLimits& limits, const SwivelCircle& c, const glm::dmat3& torso,
                                     bool has_hand_goal, const glm::dmat3& hand_goal);

// The feasible arcs, in increasing order of lo; one arc [-pi, pi] when everything is feasible.
std::vector<Arc> feasible_arcs(const SwivelConstraints& k);

// The feasible psi nearest to `wanted` (circular distance). When nothing is feasible, the psi of
// least violation, with *feasible set to false.
double nearest_feasible(const SwivelConstraints& k, double wanted, bool* feasible);

} // namespace duet::ik
