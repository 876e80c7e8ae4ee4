#include "tlm/components/hydraulic/HydraulicSlitOrifice.hpp"

#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

#include <algorithm>
#include <cmath>

namespace koppla::tlm {

void HydraulicSlitOrifice::configure(Configurator& c) {
    c.description("Slit orifice from laminar to turbulent flow, Q-type (Hopsan's generated "
                  "equations)");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.input("b", "Orifice cross section hight", "m2", 0.0001, _b); // Hopsan's unit string (m)
    c.input("rho", "Oil density", "kg/m3", 870.0, _rho);
    c.input("visc", "Dynamic viscosity ", "m", 0.12, _visc); // Hopsan's unit string (Pa s)
    c.input("Ao", "Orifice area", "m2", 1e-7, _Ao);
    c.input("So", "Orifice flow section perimeter", "m", 0.002, _So);
    c.input("lo", "Length", "m", 0.001, _lo);
    c.input("Cd", "Turbulent discharge coeff", "", 0.611, _Cd);
    c.input("del", "Laminar flow coefficient", "", 0.157, _del);
    c.input("sf", "Shape factor round=1, rectangle=0.", "", 0.0, _sf);
    c.output("Ro", "Rynolds number", "", _Ro);
    c.output("DRL", "dh Ro/lo", "", _DRL);
    c.output("Cde", "Efficient discharge coeff", "", _Cde, 0.611);
}

void HydraulicSlitOrifice::initialize() {
    if (!(_rho() > 0.0)) fail("rho must be positive, got {}", _rho());
    _pr1 = _p1.p();
    _q1 = _p1.q();
    _pr2 = _p2.p();
    _q2 = _p2.q();
}

// q2 = 8 dp/S^(1/4) with S = (1024 Ao^8 del^8 rho^2 dp^2 + visc^4 Cd^4 So^4 X^2)/(Ao^12 Cd^4
// del^8), X = Ao^2 + 64 del^4 lo^2 (3 - sf)^2 So^2: turbulent Cd Ao sqrt(2 |dp|/rho) sign(dp)
// for large dp, laminar 8 Ao^3 del^2 dp/(visc So sqrt(X)) for small, blended in the fourth
// power. p1 = max(c1 + Zc1 q1 on(p1), 0) with q1 of the previous iteration (as Hopsan, not part
// of the Newton system), p2 = max(c2 + Zc2 q2 on(p2), 0), on(p) = 1 for p > 0. Two damped Newton
// iterations from the previous step's solution.
void HydraulicSlitOrifice::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double rho = _rho(), visc = _visc(), Ao = _Ao(), So = _So(), lo = _lo(), Cd = _Cd();
    const double del = _del(), sf = _sf();
    const double Ao2 = Ao * Ao, Ao4 = Ao2 * Ao2, Cd4 = std::pow(Cd, 4), del4 = std::pow(del, 4);
    const double del8 = del4 * del4, So2 = So * So, v4 = std::pow(visc, 4), s3 = sf - 3.0;
    const double lam =
        Ao4 * Cd4 * So2 * So2 * v4 +
        128.0 * Ao2 * Cd4 * del4 * lo * lo * s3 * s3 * So2 * So2 * So2 * v4 +
        4096.0 * Cd4 * del8 * std::pow(lo, 4) * std::pow(s3, 4) * std::pow(So, 8) * v4;
    const double scale = std::pow(Ao, 12) * Cd4 * del8;
    const double turb = 1024.0 * std::pow(Ao, 8) * del8 * rho * rho;
    std::array<double, 3> s{_q2, _pr1, _pr2};
    for (int iter = 1; iter <= 2; ++iter) {
        const double q2 = s[0], p1 = s[1], p2 = s[2], dp = p1 - p2;
        const double S = (turb * dp * dp + lam) / scale;
        const double root4 = std::pow(S, 0.25);
        const double on2 = onPositive(p2);
        const double port2 = c2 + q2 * Zc2 * on2;
        std::array<double, 3> F{
            q2 - 8.0 * dp / root4,
            p1 - std::max(c1 + _q1 * Zc1 * onPositive(p1), 0.0),
            p2 - std::max(port2, 0.0),
        };
        // d/dp1 of 8 dp S^(-1/4), dS/dp1 = 2 turb dp/scale.
        const double j01 =
            4096.0 * dp * dp * rho * rho / (Ao4 * Cd4 * std::pow(S, 1.25)) - 8.0 / root4;
        NewtonMatrix<3> J{};
        J[0] = {1.0, j01, -j01};
        J[1] = {0.0, 1.0, 0.0};
        J[2] = {-(Zc2 * dxLowLimit(port2, 0.0) * on2), 0.0, 1.0};
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
        _q1 = -s[0];
    }
    _q2 = s[0];
    _pr1 = s[1];
    _pr2 = s[2];
    const double Ro = 4.0 * rho * std::fabs(_q2) / (So * visc);
    _Ro.set(Ro);
    _DRL.set(2.0 * _b() * Ro / (0.1 * _b() + lo));
    _Cde.set(std::fabs(_q2) /
             (std::sqrt(2.0) * Ao * std::sqrt((0.1 + std::fabs(_pr1 - _pr2)) / rho)));
    _p1.p() = _pr1;
    _p1.q() = _q1;
    _p2.p() = _pr2;
    _p2.q() = _q2;
}

} // namespace koppla::tlm
