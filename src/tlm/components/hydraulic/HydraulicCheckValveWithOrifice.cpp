#include "tlm/components/hydraulic/HydraulicCheckValveWithOrifice.hpp"

#include "tlm/numerics/Hydraulics.hpp"

#include <algorithm>

namespace koppla::tlm {

void HydraulicCheckValveWithOrifice::configure(Configurator& c) {
    c.description("Check valve with orifice: turbulent flow, K_s from P1 to P2, K_r back");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.input("K_s", "Restrictor Coefficient", "m^3/(s Pa^0.5)", 5e-7, _Ks);
    c.input("K_r", "Restrictor Coefficient In Opposite Direction", "m^3/(s Pa^0.5)", 5e-9, _Kr);
}

void HydraulicCheckValveWithOrifice::initialize() {}

// q2 = turbulent flow with K = K_s if c1 > c2, else K_r. Cavitation (a port pressure below zero):
// that port gets c = Zc = 0 and, as Hopsan, the flow is solved again only forward (c1 > c2, with
// the coefficient chosen before); backward it is then zero. Pressures clamped at zero.
void HydraulicCheckValveWithOrifice::step(double) {
    double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double K = c1 > c2 ? _Ks() : _Kr();
    double q2 = turbulentFlow(K, c1, c2, Zc1, Zc2);
    double p1 = c1 - Zc1 * q2, p2 = c2 + Zc2 * q2;
    if (p1 < 0.0 || p2 < 0.0) {
        if (p1 < 0.0) c1 = Zc1 = 0.0;
        if (p2 < 0.0) c2 = Zc2 = 0.0;
        q2 = c1 > c2 ? turbulentFlow(K, c1, c2, Zc1, Zc2) : 0.0;
        p1 = std::max(c1 - Zc1 * q2, 0.0);
        p2 = std::max(c2 + Zc2 * q2, 0.0);
    }
    _p1.p() = p1;
    _p1.q() = -q2;
    _p2.p() = p2;
    _p2.q() = q2;
}

} // namespace koppla::tlm
