#include "tlm/components/hydraulic/HydraulicFixedDisplacementPump.hpp"

#include <algorithm>
#include <numbers>

namespace koppla::tlm {

void HydraulicFixedDisplacementPump::configure(Configurator& c) {
    c.description("Fixed displacement pump: q = D_p n_p/(2 pi) minus leakage, from P1 to P2");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.output("a", "Angle", "rad", _angle, 0.0);
    c.input("n_p", "Angular Velocity", "rad/s", 250.0, _n);
    c.input("D_p", "Displacement", "m^3/rev", 5e-5, _D);
    c.input("C_lp", "Leakage coefficient", "m^3/(s Pa)", 1e-12, _Cl);
}

void HydraulicFixedDisplacementPump::initialize() {
    _angle.set(0.0);
}

void HydraulicFixedDisplacementPump::step(double) {
    const double n = _n(), Cl = _Cl();
    const double qIdeal = _D() * n / (2.0 * std::numbers::pi);
    double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    double q2 = deliveredFlow(qIdeal, Cl, c1, c2, Zc1, Zc2);
    q2 = limitFlowByPressure(q2, c1, c2, Zc1, Zc2);
    const double q2Limited = q2;
    double p1 = c1 - Zc1 * q2;
    double p2 = c2 + Zc2 * q2;
    if (p1 < 0.0 || p2 < 0.0) {
        // Cavitation (as Hopsan): a port below zero pressure gets c = Zc = 0 and the flow is
        // solved again; a cavitating inlet delivers nothing forward, a cavitating outlet takes
        // nothing back. p1 is evaluated with the flow from before the new solve.
        if (p1 < 0.0) c1 = Zc1 = 0.0;
        if (p2 < 0.0) c2 = Zc2 = 0.0;
        q2 = deliveredFlow(qIdeal, Cl, c1, c2, Zc1, Zc2);
        p1 = c1 - Zc1 * q2Limited;
        p2 = c2 + Zc2 * q2;
        if (p1 <= 0.0) {
            p1 = 0.0;
            q2 = std::min(q2, 0.0);
        }
        if (p2 <= 0.0) {
            p2 = 0.0;
            q2 = std::max(q2, 0.0);
        }
    }
    _p1.p() = p1;
    _p1.q() = -q2;
    _p2.p() = p2;
    _p2.q() = q2;
    _angle.set(_angle.get() + n * _timestep);
}

} // namespace koppla::tlm
