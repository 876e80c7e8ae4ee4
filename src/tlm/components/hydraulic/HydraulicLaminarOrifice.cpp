#include "tlm/components/hydraulic/HydraulicLaminarOrifice.hpp"

#include <algorithm>
#include <cmath>

namespace koppla::tlm {

void HydraulicLaminarOrifice::configure(Configurator& c) {
    c.description("Laminar orifice: q = Kc (p1 - p2)");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.input("Kc", "Pressure-flow coefficient", "m^5/(N s)", 1e-11, _Kc);
}

void HydraulicLaminarOrifice::step(double) {
    double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double Kc = std::fabs(_Kc());
    // Substituting p1 = c1 + Zc1 q1, p2 = c2 + Zc2 q2, q1 = -q2 into q2 = Kc (p1 - p2).
    double q2 = Kc * (c1 - c2) / (1.0 + Kc * (Zc1 + Zc2));
    double p1 = c1 - q2 * Zc1;
    double p2 = c2 + q2 * Zc2;
    if (p1 < 0.0 || p2 < 0.0) {
        // Cavitation: a port below zero pressure is held at p = 0 (c = Zc = 0) and q solved again.
        if (p1 < 0.0) c1 = Zc1 = 0.0;
        if (p2 < 0.0) c2 = Zc2 = 0.0;
        q2 = Kc * (c1 - c2) / (1.0 + Kc * (Zc1 + Zc2));
        p1 = std::max(c1 - q2 * Zc1, 0.0);
        p2 = std::max(c2 + q2 * Zc2, 0.0);
    }
    _p1.p() = p1;
    _p1.q() = -q2;
    _p2.p() = p2;
    _p2.q() = q2;
}

} // namespace koppla::tlm
