#pragma once
// The penalty law of *CONTACT_AUTOMATIC_SURFACE_TO_SURFACE with SOFT = 0 (docs/theory/contact.md
// §3): a linear spring k per node-segment pair and a viscous damper of VDC percent of critical.

#include <algorithm>
#include <cmath>

namespace koppla::fe::contact {

// k = SLSFAC * SF * K * A^2 / V for a segment of area A bounding a solid of volume V and bulk
// modulus K (LS-DYNA theory manual, penalty method; OpenRadioss i7sti3.F: SLSFAC*A*A*BULK/VOL).
inline double segmentStiffness(double slsfac, double sf, double bulk, double area, double volume) {
    return slsfac * sf * bulk * area * area / volume;
}

// Damping coefficient c = (VDC/100) * 2 m omega with m = min(m1, m2) and
// omega = sqrt(k (m1 + m2) / (m1 m2)) (LS-DYNA *CONTACT card 2, VDC).
inline double dampingCoefficient(double vdc, double k, double m1, double m2) {
    if (vdc <= 0.0 || m1 <= 0.0 || m2 <= 0.0) return 0.0;
    const double omega = std::sqrt(k * (m1 + m2) / (m1 * m2));
    return vdc / 100.0 * 2.0 * std::min(m1, m2) * omega;
}

// Upper limit of a pair's stiffness for the explicit step dt: k <= beta m* / dt^2, i.e. the pair's
// own frequency sqrt(k / m*) stays below sqrt(beta) / dt. Segment stiffness scales with the
// segment (K A^2 / V) but a node's lumped mass with its share of the elements, so at the edges
// and corners of a contact face (half, quarter mass) the formula alone gives a local frequency
// that, added to the element's, breaks the element's own step (docs/theory/contact.md §3).
inline constexpr double kStiffnessStabilityLimit = 0.25;
inline double stableStiffness(double k, double m1, double m2, double dt) {
    if (dt <= 0.0) return k;
    const double mStar = m1 * m2 / (m1 + m2);
    return std::min(k, kStiffnessStabilityLimit * mStar / (dt * dt));
}

// The damper over the step (docs/theory/contact.md §3), in the central-difference form of a
// dashpot: it acts on the relative normal velocity at t^n, the mean of v^{n-1/2} (vNow) and
// v^{n+1/2}, where v^{n+1/2} = vStar + S dt F / m* includes the damper itself. vStar is the pair's
// relative velocity at the end of the step predicted without the damper (from the element forces
// and the pair's spring), m* = m1 m2 / (m1 + m2), S = 2 dampers on the same relative motion (the
// two sides of a two-way contact). With a = c dt / m*:
//   F = -c (vNow + vStar) / 2 / (1 + S a / 2).
// For a pure dashpot the relative velocity decays by (1 - S a / 2) / (1 + S a / 2) per step,
// second-order close to exp(-S a) and never growing, so VDC needs no stability cap; only where
// S a > 2 would that ratio turn negative, and there F is limited to stopping the relative motion.
inline constexpr double kDamperSides = 2.0;
inline double dampingForce(double c, double vNow, double vStar, double m1, double m2, double dt) {
    if (c <= 0.0) return 0.0;
    const double mStar = m1 * m2 / (m1 + m2);
    const double half = 0.5 * kDamperSides * c * dt / mStar;
    const double F = -0.5 * c * (vNow + vStar) / (1.0 + half);
    if (dt > 0.0 && half > 1.0) {
        const double stop = -mStar * vStar / (kDamperSides * dt); // brings v^{n+1/2} to zero
        if (std::fabs(F) > std::fabs(stop)) return stop;
    }
    return F;
}

// The tied contact's damper (explicit, on the mean of the last two half-step velocities): made
// stable by c / (1 + c dt / (gamma m*)) (docs/theory/contact.md §5).
inline constexpr double kDampingStabilityLimit = 0.2;

// Normal force magnitude on the node, split into the spring part k d (d > 0 the penetration) and
// the damper part (pushes while approaching, pulls while separating). The sum is cut off at zero:
// contact never pulls; the cut is charged to the damper, so the spring force stays k d.
struct NormalForce {
    double penalty = 0.0, damping = 0.0;
};
inline NormalForce normalForce(double k, double d, double damping) {
    NormalForce f{k * d, damping};
    if (f.penalty + f.damping < 0.0) f.damping = -f.penalty;
    return f;
}

} // namespace koppla::fe::contact
