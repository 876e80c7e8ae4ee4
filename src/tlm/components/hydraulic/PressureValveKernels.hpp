#pragma once
// Shared pieces of Hopsan's first-order pressure valves (pressure controlled, compensating,
// reducing, drop, over-centre; docs/components/HydraulicPressureControlledValve.md): the
// opening x0 is the flow coefficient of q = x0 sqrt(dp), set by a force balance, passed
// through a hysteresis band and a first-order lag clamped to [0, x0_max].

#include "tlm/Node.hpp"
#include "tlm/numerics/TransferFunction.hpp"

#include <algorithm>
#include <cmath>

namespace koppla::tlm {

// Hopsan's ValveHysteresis: keeps xd inside [xs - xh/2, xs + xh/2], testing the lower bound
// first (which decides the value when a negative stiffness turns the band inside out).
inline double valveHysteresis(double xs, double xh, double xd) {
    if (xd < xs - 0.5 * xh) return xs - 0.5 * xh;
    if (xd > xs + 0.5 * xh) return xs + 0.5 * xh;
    return xd;
}

// Stiffness terms of the force balance with flow forces (Krus): b1 = sqrt(dp)/k_total from the
// spring (Cs) and flow forces (Cf, only when opening, dp > 0); gamma and b2 account for the
// pressure drop the valve's own flow causes through the line impedances Zs = Zc1 + Zc2.
struct OpeningStiffness {
    double b1, gamma, b2;
};

inline OpeningStiffness openingStiffness(double Cs, double Cf, double dp, double Zs,
                                         double x0Prev) {
    const double dpCf = dp * Cf;
    const double b1 = dpCf < 0.0 ? Cs : Cs + dpCf;
    const double root = std::sqrt(std::fabs(dp));
    const double den = 2.0 * root + Zs * x0Prev;
    const double gamma = den != 0.0 ? 2.0 * root / den : 1.0;
    return {b1, gamma, std::max(gamma * Zs * root, 0.0)};
}

// The spool lag x0 = xsh / (1 + s/wc), Tustin, clamped to [0, x0_max].
class ValveOpeningLag {
public:
    void initialize(double dt, double wCutoff, double x0Start, double x0Max) {
        const double num[2] = {1.0, 0.0};
        const double den[2] = {1.0, 1.0 / wCutoff};
        _filter.initialize(dt, num, den, x0Start, x0Start, 0.0, x0Max);
    }
    void setCutoff(double wCutoff) {
        const double num[2] = {1.0, 0.0};
        const double den[2] = {1.0, 1.0 / wCutoff};
        _filter.setNumDen(num, den);
    }
    double update(double xsh) { return _filter.update(xsh); }

private:
    FirstOrderTransferFunction _filter;
};

// A pilot port of these valves takes no flow: p = max(c, 0), its flow is left untouched.
inline void holdPilotPressure(const HydraulicNode& n) {
    n.p() = std::max(0.0, n.c());
}

} // namespace koppla::tlm
