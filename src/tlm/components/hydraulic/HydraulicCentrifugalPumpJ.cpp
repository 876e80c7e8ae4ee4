#include "tlm/components/hydraulic/HydraulicCentrifugalPumpJ.hpp"

#include "tlm/components/hydraulic/CentrifugalPumpLaw.hpp"
#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

#include <algorithm>
#include <cmath>

namespace koppla::tlm {

void HydraulicCentrifugalPumpJ::configure(Configurator& c) {
    c.description("Centrifugal pump with shaft inertia, Q-type (Hopsan's generated equations)");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.powerPort("Pmr1", _pm);
    c.input("kl", "Flow loss koeff.", "", 0.1, _kl);
    c.input("b", "outlet axial width", "m", 0.03, _b);
    c.input("d", "Diameter", "m", 0.3, _d);
    c.input("beta2", "Outlet flow angle", "rad", 1.57, _beta2);
    c.input("Ap", "outlet flow area", "m2", 0.001, _Ap);
    c.input("rho", "Fluid density", "kg/m2", 870.0, _rho); // Hopsan's unit string
    c.input("Kcp", "Leakage coeff", "m3/s/Pa", 1e-11, _Kcp);
    c.input("Bp", "Visc friction coeff", "Nm/rad/s", 0.1, _Bp);
    c.input("Jp", "Visc friction coeff", "N/m/s", 0.1, _Jp); // Hopsan's text: the inertia, kg m^2
    c.output("q2e", "uncorrected flow", "m3/s", _q2e);
    c.output("Pin", "input power", "W", _Pin);
    c.output("Pout", "output power", "W", _Pout);
}

// The part of the speed's trapezoidal integral that the next step takes from this one.
void HydraulicCentrifugalPumpJ::updateDelayed() {
    const double dt = _timestep, Ap2 = _Ap() * _Ap(), Kcp = _Kcp(), kl = _kl(), rho = _rho();
    const double Bp = _Bp(), Jp = _Jp(), p1 = _pr1, p2 = _pr2, q2 = _q2, qe = _qe, T = _T, w = _w;
    const double aw = std::fabs(w);
    _delayed = (1.0 * Ap2 * Kcp * dt * p1 * p1 - 2.0 * Ap2 * Kcp * dt * p1 * p2 +
                1.0 * Ap2 * Kcp * dt * p2 * p2 - 1.0 * Ap2 * dt * p1 * qe +
                1.0 * Ap2 * dt * p2 * qe - 0.5 * Kcp * kl * dt * p1 * q2 * q2 * rho +
                0.5 * Kcp * kl * dt * p2 * q2 * q2 * rho + 0.5 * kl * dt * q2 * q2 * qe * rho -
                0.001 * Ap2 * dt * T + 0.002 * Ap2 * Jp * w - 0.001 * Ap2 * Bp * dt * w -
                1.0 * Ap2 * dt * T * aw + 2.0 * Ap2 * Jp * w * aw - 1.0 * Ap2 * Bp * dt * w * aw) /
               (-0.002 * Ap2 * Jp - 0.001 * Ap2 * Bp * dt - 2.0 * Ap2 * Jp * aw -
                1.0 * Ap2 * Bp * dt * aw);
}

void HydraulicCentrifugalPumpJ::initialize() {
    if (!(_rho() > 0.0) || !(_kl() > 0.0) || !(_Ap() > 0.0) || _b() == 0.0)
        fail("rho, kl and Ap must be positive and b not zero");
    if (!(_Jp() > 0.0)) fail("Jp must be positive, got {}", _Jp());
    _pr1 = _p1.p();
    _pr2 = _p2.p();
    _q2 = _p2.q();
    _T = _pm.T();
    _theta = _pm.a();
    _w = _pm.w();
    _Je = _pm.Je();
    _qe = _q2e.get();
    updateDelayed();
}

// The pump of HydraulicCentrifugalPump with the speed w of the port as a state: the shaft
// Jp w' + Bp w = -T + P/(0.001 + |w|), P the hydraulic power the impeller gives the oil
// (delivered, leakage and flow loss), so the pump decelerates a shaft turning at w < 0 (Hopsan's
// convention for this component); the impeller flow q2e from Euler's equation with the slip
// term + rho w q2e rho cot(beta2)/(2 pi b); the outlet flow q2 = q2e for p1 > 0; p1 =
// max(c1 - Zc1 q2, 0), p2 = max(c2 + Zc2 q2, 0) with q2 of the previous iteration. Two damped
// Newton iterations from the previous step's solution.
void HydraulicCentrifugalPumpJ::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double cm = _pm.c(), Zcm = _pm.Zc(), dt = _timestep;
    const double kl = _kl(), b = _b(), d = _d(), Ap = _Ap(), rho = _rho(), Kcp = _Kcp();
    const double Bp = _Bp(), Jp = _Jp(), ct = cot(_beta2()), Ap2 = Ap * Ap;
    std::array<double, 5> s{_qe, _w, _pr1, _pr2, _T};
    for (int iter = 1; iter <= 2; ++iter) {
        const double qe = s[0], w = s[1], p1 = s[2], p2 = s[3], T = s[4], dp = p1 - p2;
        const double q2 = _q2, aw = std::fabs(w), daw = w < 0.0 ? -1.0 : 1.0;
        const double on = limit(onNegative(q2) + onPositive(p1), 0.0, 1.0);
        const double head = rho * w * (0.25 * b * d * d * w + 0.159155 * qe * rho * ct) / b;
        const double arg = 2.0 * (dp + head) / (kl * rho);
        const double dss = dxSignedSquareL(arg, 10.0);
        const double D0 = -0.002 * Jp - 0.001 * Bp * dt - 2.0 * Jp * aw - 1.0 * Bp * dt * aw;
        const double den = Ap2 * D0;
        const double N = kl * q2 * q2 * (-0.5 * Kcp * p1 + 0.5 * Kcp * p2 + 0.5 * qe) * rho +
                         Ap2 * (Kcp * dp * dp - dp * qe - 0.001 * T) - Ap2 * T * aw;
        std::array<double, 5> F{
            qe - on * (Kcp * dp + Ap * signedSquareL(arg, 10.0)),
            w + dt * N / den + _delayed,
            p1 - std::max(c1 - q2 * Zc1, 0.0),
            p2 - std::max(c2 + q2 * Zc2, 0.0),
            -cm + T - w * Zcm,
        };
        const double j02 = -((Kcp + 2.0 * Ap * dss / (kl * rho)) * on);
        const double dD0 = -2.0 * Jp * daw - 1.0 * Bp * dt * daw;
        NewtonMatrix<5> J{};
        J[0] = {1.0 - 0.31831 * Ap * rho * w * ct * dss * on / (b * kl),
                -2.0 * Ap *
                    (0.25 * d * d * rho * w +
                     rho * (0.25 * b * d * d * w + 0.159155 * qe * rho * ct) / b) *
                    dss * on / (kl * rho),
                j02, -j02, 0.0};
        J[1] = {dt * (Ap2 * -dp + 0.5 * kl * q2 * q2 * rho) / den,
                1.0 - dt * N * dD0 / (Ap2 * D0 * D0) + dt * (-Ap2 * T * daw) / den,
                dt * (Ap2 * (2.0 * Kcp * dp - qe) - 0.5 * Kcp * kl * q2 * q2 * rho) / den,
                dt * (Ap2 * (-2.0 * Kcp * dp + qe) + 0.5 * Kcp * kl * q2 * q2 * rho) / den,
                dt * (-0.001 * Ap2 - Ap2 * aw) / den};
        J[2] = {0.0, 0.0, 1.0, 0.0, 0.0};
        J[3] = {0.0, 0.0, 0.0, 1.0, 0.0};
        J[4] = {0.0, -Zcm, 0.0, 0.0, 1.0};
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
        _q2 = s[0] * onPositive(s[2]);
    }
    _qe = s[0];
    _w = s[1];
    _pr1 = s[2];
    _pr2 = s[3];
    _T = s[4];
    updateDelayed();
    _p1.p() = _pr1;
    _p1.q() = -_q2;
    _p2.p() = _pr2;
    _p2.q() = _q2;
    _pm.T() = _T;
    _pm.a() = _theta; // as Hopsan: the angle is not integrated (it keeps its start value)
    _pm.w() = _w;
    _pm.Je() = _Je; // and the equivalent inertia is its start value
    _q2e.set(_qe);
    _Pin.set(-(_T * _w));
    _Pout.set((-_pr1 + _pr2) * _q2);
}

} // namespace koppla::tlm
