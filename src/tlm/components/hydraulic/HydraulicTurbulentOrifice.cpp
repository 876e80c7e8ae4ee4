#include "tlm/components/hydraulic/HydraulicTurbulentOrifice.hpp"

#include "tlm/numerics/Hydraulics.hpp"

#include <algorithm>
#include <cmath>

namespace koppla::tlm {

void HydraulicTurbulentOrifice::configure(Configurator& c) {
    c.description("Turbulent orifice: q = C_q A sqrt(2 (p1 - p2)/rho)");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.input("A", "Area", "m^2", 1e-5, _A);
    c.input("C_q", "Flow coefficient", "-", 0.67, _Cq);
    c.input("rho", "Oil density", "kg/m^3", 870.0, _rho);
}

void HydraulicTurbulentOrifice::initialize() {
    if (!(_rho() > 0.0)) fail("rho must be positive, got {}", _rho());
    step(_startTime); // as Hopsan: p and q are consistent before the first step
}

void HydraulicTurbulentOrifice::step(double) {
    double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double Ks = _Cq() * std::fabs(_A()) * _flowRoot(_rho());
    double q2 = turbulentFlow(Ks, c1, c2, Zc1, Zc2);
    double p1 = c1 - Zc1 * q2;
    double p2 = c2 + Zc2 * q2;
    if (p1 < 0.0 || p2 < 0.0) {
        // Cavitation: a port below zero pressure is held at p = 0 (c = Zc = 0), q solved again.
        if (p1 < 0.0) c1 = Zc1 = 0.0;
        if (p2 < 0.0) c2 = Zc2 = 0.0;
        q2 = turbulentFlow(Ks, c1, c2, Zc1, Zc2);
        p1 = std::max(c1 - Zc1 * q2, 0.0);
        p2 = std::max(c2 + Zc2 * q2, 0.0);
    }
    _p1.p() = p1;
    _p1.q() = -q2;
    _p2.p() = p2;
    _p2.q() = q2;
}

} // namespace koppla::tlm
