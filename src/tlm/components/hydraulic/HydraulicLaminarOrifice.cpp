#include "tlm/components/hydraulic/HydraulicLaminarOrifice.hpp"

#include "tlm/numerics/Hydraulics.hpp"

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
    const double Kc = std::fabs(_Kc());
    // Substituting p1 = c1 + Zc1 q1, p2 = c2 + Zc2 q2, q1 = -q2 into q2 = Kc (p1 - p2).
    solveRestriction(_p1, _p2, [Kc](double c1, double c2, double Zc1, double Zc2) {
        return Kc * (c1 - c2) / (1.0 + Kc * (Zc1 + Zc2));
    });
}

} // namespace koppla::tlm
