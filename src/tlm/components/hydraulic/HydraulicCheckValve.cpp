#include "tlm/components/hydraulic/HydraulicCheckValve.hpp"

#include "tlm/numerics/Hydraulics.hpp"

#include <algorithm>

namespace koppla::tlm {

namespace {
// Flow from P1 to P2: the turbulent root when the valve opens (c1 > c2), else none.
double checkValveFlow(double Ks, double c1, double c2, double Zc1, double Zc2) {
    return c1 > c2 ? turbulentFlow(Ks, c1, c2, Zc1, Zc2) : 0.0;
}
} // namespace

void HydraulicCheckValve::configure(Configurator& c) {
    c.description("Check valve: turbulent flow from P1 to P2, no flow back");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.input("K_s", "Restrictor Coefficient", "m^3/(s Pa^0.5)", 5e-7, _Ks);
    c.output("x", "Position (for animation)", "-", _x, 0.0);
}

void HydraulicCheckValve::step(double) {
    double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double Ks = _Ks();
    const bool open = c1 > c2; // decided on the waves before any cavitation correction
    double q2 = checkValveFlow(Ks, c1, c2, Zc1, Zc2);
    double p1 = c1 - Zc1 * q2;
    double p2 = c2 + Zc2 * q2;
    if (p1 < 0.0 || p2 < 0.0) {
        // Cavitation: a port below zero pressure is held at p = 0 (c = Zc = 0), q solved again.
        if (p1 < 0.0) c1 = Zc1 = 0.0;
        if (p2 < 0.0) c2 = Zc2 = 0.0;
        q2 = checkValveFlow(Ks, c1, c2, Zc1, Zc2);
        p1 = std::max(c1 - Zc1 * q2, 0.0);
        p2 = std::max(c2 + Zc2 * q2, 0.0);
    }
    _p1.p() = p1;
    _p1.q() = -q2;
    _p2.p() = p2;
    _p2.q() = q2;
    _x.set(open ? 1.0 : 0.0);
}

} // namespace koppla::tlm
