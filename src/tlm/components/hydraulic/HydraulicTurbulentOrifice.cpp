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
    const double Ks = _Cq() * std::fabs(_A()) * _flowRoot(_rho());
    solveRestriction(_p1, _p2, [Ks](double c1, double c2, double Zc1, double Zc2) {
        return turbulentFlow(Ks, c1, c2, Zc1, Zc2);
    });
}

} // namespace koppla::tlm
