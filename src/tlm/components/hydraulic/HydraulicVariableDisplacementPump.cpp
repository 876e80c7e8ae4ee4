#include "tlm/components/hydraulic/HydraulicVariableDisplacementPump.hpp"

#include "tlm/components/hydraulic/HydraulicFixedDisplacementPump.hpp"

#include <numbers>

namespace koppla::tlm {

void HydraulicVariableDisplacementPump::configure(Configurator& c) {
    c.description("Variable displacement pump: q = eps D_p omega_p/(2 pi) minus leakage, from P1 "
                  "to P2");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.output("a", "Angle", "rad", _angle, 0.0);
    c.input("eps", "Displacement setting", "-", 1.0, _eps);
    c.input("omega_p", "Angular velocity", "rad/s", 50.0, _omega);
    c.input("D_p", "Displacement", "m^3/rev", 5e-5, _D);
    c.input("K_cp", "Leakage coefficient", "m^3/(s Pa)", 1e-12, _Kcp);
}

// No initialize(): as Hopsan, the angle starts from the start value of `a`. There is no
// cavitation rule beyond the pressure limit of the flow.
void HydraulicVariableDisplacementPump::step(double) {
    using Pump = HydraulicFixedDisplacementPump;
    const double omega = _omega();
    const double qIdeal = _D() * omega * _eps() / (2.0 * std::numbers::pi);
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    double q2 = Pump::deliveredFlow(qIdeal, _Kcp(), c1, c2, Zc1, Zc2);
    q2 = Pump::limitFlowByPressure(q2, c1, c2, Zc1, Zc2);
    _p1.p() = c1 - Zc1 * q2;
    _p1.q() = -q2;
    _p2.p() = c2 + Zc2 * q2;
    _p2.q() = q2;
    _angle.set(_angle.get() + omega * _timestep);
}

} // namespace koppla::tlm
