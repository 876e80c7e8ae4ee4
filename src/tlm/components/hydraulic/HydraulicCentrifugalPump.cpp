#include "tlm/components/hydraulic/HydraulicCentrifugalPump.hpp"

#include "tlm/components/hydraulic/CentrifugalPumpLaw.hpp"
#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

#include <algorithm>

namespace koppla::tlm {

void HydraulicCentrifugalPump::configure(Configurator& c) {
    c.description("Centrifugal pump at a given speed, Q-type (Hopsan's generated equations)");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.input("omegap", "Speed", "rad/s", 157.0, _omegap);
    c.input("kl", "Flow loss koeff.", "", 0.1, _kl);
    c.input("b", "outlet axial width", "m", 0.03, _b);
    c.input("d", "Diameter", "m", 0.3, _d);
    c.input("beta2", "Outlet flow angle", "rad", 1.57, _beta2);
    c.input("Ap", "outlet flow area", "m2", 0.001, _Ap);
    c.input("rho", "Fluid density", "kg/m2", 870.0, _rho); // Hopsan's unit string
    c.input("Kcp", "Leakage coeff", "m3/s/Pa", 1e-11, _Kcp);
    c.input("Bp", "Visc friction coeff", "Nm/rad/s", 0.1, _Bp);
    c.output("q2e", "uncorrected flow", "m3/s", _q2e);
    c.output("torp", "torque", "Nm", _torp);
    c.output("Pin", "input power", "W", _Pin);
    c.output("Pout", "output power", "W", _Pout);
}

void HydraulicCentrifugalPump::initialize() {
    if (!(_rho() > 0.0) || !(_kl() > 0.0) || !(_Ap() > 0.0) || _b() == 0.0)
        fail("rho, kl and Ap must be positive and b not zero");
    _pr1 = _p1.p();
    _pr2 = _p2.p();
    _q2 = _p2.q();
    _tor = _torp.get();
}

// The pressure rise over the impeller from Euler's equation, dp_E = rho omega (u2 - 1/(2 pi)
// q2 rho cot(beta2)/b) with u2 = b d^2 omega/4 (Hopsan's expression, the density twice in the
// slip term), drives the flow through the loss kl rho q^2/(2 Ap^2):
//   q2 = on (Kcp (p1 - p2) + Ap signedSquareL(2 (p1 - p2 + dp_E)/(kl rho), 10)),
// on = 1 unless the inlet is empty (p1 <= 0) with a forward flow; the torque from the power
// balance; p1 = max(c1 - Zc1 q2, 0), p2 = max(c2 + Zc2 q2, 0). Two damped Newton iterations from
// the previous step's solution. q2e is declared by Hopsan but never computed (it keeps its start
// value).
void HydraulicCentrifugalPump::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double w = _omegap(), kl = _kl(), b = _b(), d = _d(), Ap = _Ap(), rho = _rho();
    const double Kcp = _Kcp(), Bp = _Bp(), ct = cot(_beta2());
    const double Ap2 = Ap * Ap, wDen = Ap2 * (-0.001 - 1.0 * w);
    std::array<double, 4> s{_q2, _tor, _pr1, _pr2};
    for (int iter = 1; iter <= 2; ++iter) {
        const double q2 = s[0], tor = s[1], p1 = s[2], p2 = s[3], dp = p1 - p2;
        const double on = limit(onNegative(q2) + onPositive(p1), 0.0, 1.0);
        const double arg = 2.0 *
                           (dp + w * rho * (0.25 * b * d * d * w - 0.159155 * q2 * rho * ct) / b) /
                           (kl * rho);
        const double dss = dxSignedSquareL(arg, 10.0);
        const double port1 = c1 - q2 * Zc1, port2 = c2 + q2 * Zc2;
        const double leak = -0.5 * Kcp * dp + 0.5 * q2;
        std::array<double, 4> F{
            q2 - on * (Kcp * dp + Ap * signedSquareL(arg, 10.0)),
            (Ap2 * (Bp * w * (0.001 + 1.0 * w) + Kcp * dp * dp - dp * q2) +
             kl * leak * q2 * q2 * rho) /
                    wDen +
                tor,
            p1 - std::max(port1, 0.0),
            p2 - std::max(port2, 0.0),
        };
        const double j02 = -((Kcp + 2.0 * Ap * dss / (kl * rho)) * on);
        NewtonMatrix<4> J{};
        J[0] = {1.0 + 0.31831 * Ap * w * rho * ct * dss * on / (b * kl), 0.0, j02, -j02};
        J[1] = {(Ap2 * -dp + 2.0 * kl * leak * q2 * rho + 0.5 * kl * q2 * q2 * rho) / wDen, 1.0,
                (Ap2 * (2.0 * Kcp * dp - q2) - 0.5 * Kcp * kl * q2 * q2 * rho) / wDen,
                (Ap2 * (-2.0 * Kcp * dp + q2) + 0.5 * Kcp * kl * q2 * q2 * rho) / wDen};
        J[2] = {Zc1 * dxLowLimit(port1, 0.0), 0.0, 1.0, 0.0};
        J[3] = {-(Zc2 * dxLowLimit(port2, 0.0)), 0.0, 0.0, 1.0};
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
    }
    _q2 = s[0];
    _tor = s[1];
    _pr1 = s[2];
    _pr2 = s[3];
    _p1.p() = _pr1;
    _p1.q() = -_q2;
    _p2.p() = _pr2;
    _p2.q() = _q2;
    _torp.set(_tor);
    _Pin.set(w * _tor);
    _Pout.set((-_pr1 + _pr2) * _q2);
}

} // namespace koppla::tlm
