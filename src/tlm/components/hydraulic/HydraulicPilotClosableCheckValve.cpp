#include "tlm/components/hydraulic/HydraulicPilotClosableCheckValve.hpp"

#include "tlm/numerics/Hydraulics.hpp"

#include <algorithm>

namespace koppla::tlm {

void HydraulicPilotClosableCheckValve::configure(Configurator& c) {
    c.description("Pilot-closable check valve: flow P1 -> P2 while c1 > c2 + c_pilot");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.powerPort("P_PILOT", _pilot);
    c.output("x", "Position (for animation)", "", _x, 0.0);
    c.constant("K_s", "Restrictor Coefficient", "m^3/(s Pa^0.5)", 5e-7, _Ks);
}

void HydraulicPilotClosableCheckValve::initialize() {}

// Open (x = 1) when c1 > c2 + c_pilot: turbulent flow with K_s; closed: no flow. The pilot port
// takes no flow, p_pilot = c_pilot. Cavitation as Hopsan: the negative port gets c = Zc = 0 (a
// negative pilot wave becomes 0) and the flow is solved again as a plain check valve (c1 > c2,
// the pilot no longer considered); pressures clamped at zero.
void HydraulicPilotClosableCheckValve::step(double) {
    double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc(), cPilot = _pilot.c();
    const double Ks = _Ks;
    const bool open = c1 > c2 + cPilot;
    double q2 = open ? turbulentFlow(Ks, c1, c2, Zc1, Zc2) : 0.0;
    double p1 = c1 - Zc1 * q2, p2 = c2 + Zc2 * q2;
    if (p1 < 0.0 || p2 < 0.0 || cPilot < 0.0) {
        if (p1 < 0.0) c1 = Zc1 = 0.0;
        if (p2 < 0.0) c2 = Zc2 = 0.0;
        if (cPilot < 0.0) cPilot = 0.0;
        q2 = c1 > c2 ? turbulentFlow(Ks, c1, c2, Zc1, Zc2) : 0.0;
        p1 = std::max(c1 - Zc1 * q2, 0.0);
        p2 = std::max(c2 + Zc2 * q2, 0.0);
    }
    _p1.p() = p1;
    _p1.q() = -q2;
    _p2.p() = p2;
    _p2.q() = q2;
    _pilot.p() = cPilot;
    _x.set(open ? 1.0 : 0.0);
}

} // namespace koppla::tlm
