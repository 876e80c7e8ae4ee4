#pragma once
// Shared hydraulic kernels (docs/theory/tlm.md §3).

#include "tlm/Node.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace koppla::tlm {

// Flow from port 1 to port 2 through a turbulent restriction q = Ks sign(dp) sqrt(|dp|) between
// two TLM ports (p1 = c1 - Zc1 q, p2 = c2 + Zc2 q): the closed-form root.
inline double turbulentFlow(double Ks, double c1, double c2, double Zc1, double Zc2) {
    // A closed restriction: the formulas below give exactly +0 (c1 >= c2) or -0; skip the root.
    if (Ks == 0.0) return c1 >= c2 ? 0.0 : -0.0;
    const double Zs = Zc1 + Zc2;
    const double h = 0.25 * Zs * Zs * Ks * Ks;
    if (c1 > c2) return Ks * (std::sqrt(c1 - c2 + h) - 0.5 * Ks * Zs);
    return Ks * (0.5 * Ks * Zs - std::sqrt(c2 - c1 + h));
}

// sqrt(2/rho) of the orifice equation, recomputed only when rho changes (it is constant in almost
// every model, and a division plus a root per step is a good part of a valve's cost).
class FlowRoot {
public:
    double operator()(double rho) {
        if (rho != _rho) {
            _rho = rho;
            _root = std::sqrt(2.0 / rho);
        }
        return _root;
    }

private:
    double _rho = std::numeric_limits<double>::quiet_NaN();
    double _root = 0.0;
};

// A two-port restriction between nodes n1 and n2 in TLM form: q2 = flow(c1, c2, Zc1, Zc2) is the
// flow from port 1 to port 2, p1 = c1 - Zc1 q2, p2 = c2 + Zc2 q2. Cavitation: a port whose
// pressure comes out negative is held at zero pressure (c = Zc = 0), the flow is solved again and
// both pressures are clamped at zero. Writes p and q of both nodes (q1 = -q2).
template <class Flow>
void solveRestriction(const HydraulicNode& n1, const HydraulicNode& n2, Flow&& flow) {
    double c1 = n1.c(), Zc1 = n1.Zc(), c2 = n2.c(), Zc2 = n2.Zc();
    double q2 = flow(c1, c2, Zc1, Zc2);
    double p1 = c1 - Zc1 * q2;
    double p2 = c2 + Zc2 * q2;
    if (p1 < 0.0 || p2 < 0.0) {
        if (p1 < 0.0) c1 = Zc1 = 0.0;
        if (p2 < 0.0) c2 = Zc2 = 0.0;
        q2 = flow(c1, c2, Zc1, Zc2);
        p1 = std::max(c1 - Zc1 * q2, 0.0);
        p2 = std::max(c2 + Zc2 * q2, 0.0);
    }
    n1.p() = p1;
    n1.q() = -q2;
    n2.p() = p2;
    n2.q() = q2;
}

inline double limit(double x, double lo, double hi) { return x > hi ? hi : (x < lo ? lo : x); }

// Keeps a value inside [xs - xh/2, xs + xh/2] (Hopsan's ValveHysteresis).
inline double hysteresis(double xs, double xh, double xd) {
    return limit(xd, xs - 0.5 * xh, xs + 0.5 * xh);
}

inline double sign(double x) { return x >= 0.0 ? 1.0 : -1.0; }

} // namespace koppla::tlm
