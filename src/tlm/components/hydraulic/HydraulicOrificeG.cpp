#include "tlm/components/hydraulic/HydraulicOrificeG.hpp"

#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

#include <cmath>

namespace koppla::tlm {

void HydraulicOrificeG::configure(Configurator& c) {
    c.description("Orifice from laminar to turbulent flow (geometry and viscosity), Q-type");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.input("rho", "Oil density", "kg/m3", 870.0, _rho);
    c.input("visc", "Dynamic viscosity ", "m", 0.12, _visc); // Hopsan's unit string (Pa s)
    c.input("Ao", "Orifice area", "m2", 1e-7, _Ao);
    c.input("dh", "Orifice hydraulic diameter", "m", 0.0025, _dh);
    c.input("lo", "Length", "m", 0.001, _lo);
    c.input("Cdt", "Turbulent discharge coeff", "", 0.611, _Cdt);
    c.input("del", "Laminar flow coefficient", "", 0.157, _del);
    c.input("sf", "Shape factor round=1, rectangle=0.", "", 0.0, _sf);
    c.output("Ro", "Rynolds number", "", _Ro);
    c.output("DRL", "dh Ro/lo", "", _DRL);
    c.output("Cd", "Discharge coeff", "", _Cd, 0.611);
}

void HydraulicOrificeG::initialize() {
    if (!(_rho() > 0.0)) fail("rho must be positive, got {}", _rho());
    _pr1 = _p1.p();
    _pr2 = _p2.p();
    _q2 = _p2.q();
    step(_startTime); // Hopsan's generated component takes one step here
}

// q2 = 2 dp/sqrt(S), S = (K^2 + 2 M^2 rho |dp|)/(Ao^2 Cdt^2 M^2), K = Cdt visc (dh + 32 del^2 lo
// (3 - sf)), M = del^2 dh^2: laminar q2 = 2 Ao M dp/(K/Cdt) for small dp, turbulent
// q2 = Cdt Ao sqrt(2 |dp|/rho) sign(dp) for large; p1 = max(c1 - Zc1 q2, 0),
// p2 = max(c2 + Zc2 q2, 0). Two damped Newton iterations from the previous step's solution.
void HydraulicOrificeG::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double rho = _rho(), visc = _visc(), Ao = _Ao(), dh = _dh(), lo = _lo(), Cdt = _Cdt();
    const double del = _del(), sf = _sf();
    const double K = Cdt * (dh - 32.0 * del * del * lo * (-3.0 + sf)) * visc;
    const double M = del * del * dh * dh;
    const double scale = Ao * Ao * Cdt * Cdt * M * M;
    std::array<double, 3> s{_q2, _pr1, _pr2};
    for (int iter = 1; iter <= 2; ++iter) {
        const double q2 = s[0], p1 = s[1], p2 = s[2], dp = p1 - p2;
        const double S = (K * K + 2.0 * M * M * rho * std::fabs(dp)) / scale;
        const double root = std::sqrt(S);
        const double port1 = c1 - q2 * Zc1, port2 = c2 + q2 * Zc2;
        std::array<double, 3> F{
            q2 - 2.0 * dp / root,
            p1 - std::max(port1, 0.0),
            p2 - std::max(port2, 0.0),
        };
        // d/dp1 of 2 dp S^-1/2, with dS/dp1 = 2 M^2 rho sign(dp)/scale.
        const double j01 =
            -2.0 / root + 2.0 * dp * rho * sign(dp) / (Ao * Ao * Cdt * Cdt * S * root);
        NewtonMatrix<3> J{};
        J[0] = {1.0, j01, -j01};
        J[1] = {Zc1 * dxLowLimit(port1, 0.0), 1.0, 0.0};
        J[2] = {-(Zc2 * dxLowLimit(port2, 0.0)), 0.0, 1.0};
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
    }
    _q2 = s[0];
    _pr1 = s[1];
    _pr2 = s[2];
    const double Ro = dh * rho * std::fabs(_q2) / (Ao * visc);
    _Ro.set(Ro);
    _DRL.set(dh * Ro / (0.1 * dh + lo));
    _Cd.set(std::fabs(_q2) /
            (std::sqrt(2.0) * Ao * std::sqrt((0.1 + std::fabs(_pr1 - _pr2)) / rho)));
    _p1.p() = _pr1;
    _p1.q() = -_q2;
    _p2.p() = _pr2;
    _p2.q() = _q2;
}

} // namespace koppla::tlm
