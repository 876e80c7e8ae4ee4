#include "tlm/components/hydraulic/HydraulicPressureControlledPumpG.hpp"

#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

#include <algorithm>
#include <cmath>

namespace koppla::tlm {

void HydraulicPressureControlledPumpG::configure(Configurator& c) {
    c.description("Pressure-controlled variable pump, Q-type (Hopsan's generated equations)");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.powerPort("P3", _p3);
    c.input("pdif", "Reference pressure", "Pa", 2e7, _pdif);
    c.input("speed", "Pump speed", "rad/sec", 157.0, _speed);
    c.input("rho", "Oil density", "kg/m3", 870.0, _rho);
    c.input("qmin", "Min flow at nom speed", "m3/s", 0.0, _qmin);
    c.input("Dp", "Max pump displacement", "m3", 0.00030000000000000003, _Dp);
    c.input("epsmin", "Relative min pump displacement", "", 0.0, _epsmin);
    c.input("Lp", "Pump inductance", "", 1.83e10, _Lp);
    c.input("Rp", "Pump resistance", "", 1.68e10, _Rp);
    c.input("wp1", "Reg break freq", "rad/sec", 13.3, _wp1);
    c.input("Kcp", "Pump speed", "", 1e-12, _Kcp); // Hopsan's description (a leakage coefficient)
    c.input("tauv", "Time c of control valve", "s", 0.05, _tauv);
    c.input("Tp", "Time min-full disp", "s", 0.001, _Tp);
    c.input("Tm", "Time full-min disp", "s", 0.001, _Tm);
    c.input("pnom", "Nominal pressure", "pa", 7e6, _pnom);
    c.input("speednom", "Nominal speed", "rad/s", 157.0, _speednom);
    c.output("qp", "Pump flow", "m^3/s", _qp);
    c.output("dqp", "Pump flow rate of change", "m^3/s^2", _dqp);
    c.output("eps", "Relative pump stroke", "", _eps);
}

// With the outlet pressure of the previous step, as Hopsan.
HydraulicPressureControlledPumpG::Scaled HydraulicPressureControlledPumpG::scaled() const {
    const double Dp = _Dp(), speed = _speed(), pnom = _pnom(), speednom = _speednom();
    const double qmine = 0.159155 * Dp * _epsmin() * speed, qmaxe = 0.159155 * Dp * speed;
    const double sp = std::max(speed, 0.1);
    return {qmine,
            qmaxe,
            -(((qmaxe - qmine) * std::sqrt(_pr2 / pnom)) / _Tm()),
            ((qmaxe - qmine) * std::sqrt(_pr2 / pnom)) / _Tp(),
            (_Lp() * speednom * std::sqrt(pnom / _pr2)) / sp,
            (_Rp() * speednom * std::sqrt(pnom / _pr2)) / sp,
            (_wp1() * sp) / speednom};
}

// The parts of the regulator's bilinear integrals that the next steps take from this one.
void HydraulicPressureControlledPumpG::updateDelayed(const Scaled& k, double pdif) {
    const double dt = _timestep, dt2 = dt * dt, tauv = _tauv();
    const double L = k.Lpe, R = k.Rpe, w = k.wp1e, p2 = _pr2, p3 = _pr3, dq = _dq;
    const double den =
        2.0 * L * dt * w + dt2 * R * w + 4.0 * L * tauv * w + 2.0 * dt * R * tauv * w;
    _d11 = (-8.0 * p2 + 8.0 * p3 + 8.0 * pdif + 2.0 * dq * dt2 * R * w - 8.0 * dq * L * tauv * w) /
           den;
    _d12Newest = (4.0 * p2 - 4.0 * p3 - 4.0 * pdif - 2.0 * dq * L * dt * w - 2.0 * dt * p2 * w +
                  2.0 * dt * p3 * w + 2.0 * dt * pdif * w + dq * dt2 * R * w +
                  4.0 * dq * L * tauv * w - 2.0 * dq * dt * R * tauv * w) /
                 den;
    _d21 = (-(dq * dt) - 2.0 * _q) / 2.0;
}

void HydraulicPressureControlledPumpG::initialize() {
    _pr1 = _p1.p();
    _q1 = _p1.q();
    _pr2 = _p2.p();
    _q2 = _p2.q();
    _pr3 = _p3.p();
    _q = _qp.get();
    _dq = _dqp.get();
    if (!(_pr2 > 0.0)) fail("the start pressure at P2 must be positive (it scales the regulator)");
    if (!(_pnom() > 0.0)) fail("pnom must be positive, got {}", _pnom());
    updateDelayed(scaled(), _pdif());
    _d12 = _d12Newest;
    step(_startTime); // Hopsan's generated component takes one step here
}

// The regulator drives the flow derivative dqp from the control error pdif - (p2 - p3) through
// an inductance/resistance and a valve lag (bilinear integrals), dqp limited to the stroking
// rates [dqmin, dqmax] (scaled by sqrt(p2/pnom)); qp = integral of dqp, limited to
// [qmine, qmaxe] = Dp speed/(2 pi) [epsmin, 1]; the outlet q2 = qp - Kcp (p2 - p1); the ports
// p1 = max(c1 + Zc1 q1, 0) (q1 = -q2 of the last iteration), p2 = max(c2 + Zc2 q2, 0); the pilot
// port P3 reads its wave (p3 = c3, q3 = 0). Two damped Newton iterations from the previous step.
void HydraulicPressureControlledPumpG::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc(), c3 = _p3.c();
    const double pdif = _pdif(), Kcp = _Kcp(), tauv = _tauv(), dt = _timestep;
    const Scaled k = scaled();
    const double gain =
        2.0 * (2.0 + dt * k.wp1e) / ((2.0 * k.Lpe + dt * k.Rpe) * (dt + 2.0 * tauv) * k.wp1e);
    std::array<double, 5> s{_dq, _q, _q2, _pr1, _pr2};
    for (int iter = 1; iter <= 2; ++iter) {
        const double dq = s[0], q = s[1], q2 = s[2], p1 = s[3], p2 = s[4];
        const double a = -gain * (p2 - _pr3 - pdif) - _d11 - _d12;
        const double b = dq * dt / 2.0 - _d21;
        const double port2 = c2 + q2 * Zc2;
        std::array<double, 5> F{
            dq - limit(a, k.dqmin, k.dqmax), q - limit(b, k.qmine, k.qmaxe),
            Kcp * (-p1 + p2) + q2 - q,       p1 - std::max(c1 + _q1 * Zc1, 0.0),
            p2 - std::max(port2, 0.0),
        };
        NewtonMatrix<5> J{};
        J[0] = {1.0, 0.0, 0.0, 0.0, gain * dxLimit(a, k.dqmin, k.dqmax)};
        J[1] = {-(dt * dxLimit(b, k.qmine, k.qmaxe)) / 2.0, 1.0, 0.0, 0.0, 0.0};
        J[2] = {0.0, -1.0, 1.0, -Kcp, Kcp};
        J[3] = {0.0, 0.0, 0.0, 1.0, 0.0};
        J[4] = {0.0, 0.0, -(Zc2 * dxLowLimit(port2, 0.0)), 0.0, 1.0};
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
        _q1 = -s[2];
        _pr3 = c3;
    }
    _dq = s[0];
    _q = s[1];
    _q2 = s[2];
    _pr1 = s[3];
    _pr2 = s[4];
    _d12 = _d12Newest; // the dqp integrator reaches two steps back
    updateDelayed(k, pdif);
    _p1.p() = _pr1;
    _p1.q() = _q1;
    _p2.p() = _pr2;
    _p2.q() = _q2;
    _p3.p() = _pr3;
    _p3.q() = 0.0;
    _qp.set(_q);
    _dqp.set(_dq);
    // Hopsan's eps = qp/qmaxe is infinite or NaN at zero speed; koppla writes 0 there (the
    // engine stops on a non-finite value).
    _eps.set(k.qmaxe != 0.0 ? _q / k.qmaxe : 0.0);
}

} // namespace koppla::tlm
