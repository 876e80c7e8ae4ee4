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
    const double Ks = _Ks();
    const bool open = _p1.c() > _p2.c(); // decided on the waves before any cavitation correction
    solveRestriction(_p1, _p2, [Ks](double c1, double c2, double Zc1, double Zc2) {
        return checkValveFlow(Ks, c1, c2, Zc1, Zc2);
    });
    _x.set(open ? 1.0 : 0.0);
}

} // namespace koppla::tlm
