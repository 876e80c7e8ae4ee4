#include "tlm/components/hydraulic/HydraulicPistonMkload.hpp"

#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

#include <algorithm>

namespace koppla::tlm {

void HydraulicPistonMkload::configure(Configurator& c) {
    c.description("Piston with spring-loaded mass and dry friction, Q-type (Hopsan's generated "
                  "equations)");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.powerPort("Pmp", _pm);
    c.input("A1", "Piston area 1", "m2", 0.001, _A1);
    c.input("A2", "Piston area 2", "m2", 0.001, _A2);
    c.input("SL", "Stroke", "m", 0.5, _SL);
    c.input("Cip", "Leak coeff.", "m3/(s Pa)", 0.0, _Cip);
    c.input("bp", "Visc. friction coeff.", "N/m/s", 0.0, _bp);
    c.input("mL", "Inertia", "kg", 1000.0, _mL);
    c.input("bL", "Viscous friction coefficient of load", "Ns/m", 0.0, _bL);
    c.input("kL", "Stiffness coefficient of load", "N/m", 0.0, _kL);
    c.input("fc", "Dry friction (+/-)", "N", 10.0, _fc);
    c.input("bfc", "Numerical friction factor.", "", 1.0, _bfc);
    c.input("xmin", "Limitation on stroke", "m", 0.0, _xmin);
    c.input("xmax", "Limitation on stroke", "m", 0.5, _xmax);
}

// The parts of the trapezoidal integrals that the next steps take from this one, with the load
// force G = f - A1 p1 + A2 p2 + (bL + bp) v + friction of this step.
void HydraulicPistonMkload::updateDelayed() {
    const double dt = _timestep, dt2 = dt * dt, mL = _mL(), kL = _kL(), b = _bL() + _bp();
    const double fr = limit(_bfc() * mL * _v / dt, -_fc(), _fc());
    const double G = _f - _A1() * _pr1 + _A2() * _pr2;
    const double denX = 4.0 * mL + kL * dt2;
    _d11 = (2.0 * dt2 * (G + b * _v + fr) - 8.0 * mL * _x + 2.0 * kL * dt2 * _x) / denX;
    _d12Newest = (dt2 * (G + b * _v + fr) + 4.0 * mL * _x + kL * dt2 * _x) / denX;
    _d21 = (dt * (G + fr) - 2.0 * mL * _v + b * dt * _v + kL * dt * _x) / (2.0 * mL + b * dt);
}

void HydraulicPistonMkload::initialize() {
    if (!(_mL() > 0.0)) fail("mL must be positive, got {}", _mL());
    if (_xmin() > _xmax()) fail("xmin ({}) is above xmax ({})", _xmin(), _xmax());
    _pr1 = _p1.p();
    _q1 = _p1.q();
    _pr2 = _p2.p();
    _q2 = _p2.q();
    _f = _pm.f();
    _x = _pm.x();
    _v = _pm.v();
    _me = _pm.me();
    updateDelayed();
    _d12 = _d12Newest;
}

// mL x'' + (bL + bp) x' + kL x = A1 p1 - A2 p2 - f_m - limit(bfc mL v/dt, -fc, fc) (dry friction,
// smoothed below the speed fc dt/(bfc mL)), f_m = c_m + Zc_m v, x limited to [xmin, xmax] (v
// multiplied by Hopsan's dxLimit, 1e-9, there); q1 = -A1 v - Cip (p1 - p2),
// q2 = A2 v - Cip (p2 - p1), p_i = max(c_i + Zc_i q_i, 0). Two damped Newton iterations on these
// seven equations from the previous step's solution (Hopsan's generated code).
void HydraulicPistonMkload::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double cm = _pm.c(), Zcm = _pm.Zc();
    const double A1 = _A1(), A2 = _A2(), Cip = _Cip(), mL = _mL(), kL = _kL(), fc = _fc();
    const double bfc = _bfc(), xmin = _xmin(), xmax = _xmax(), b = _bL() + _bp();
    const double dt = _timestep, dt2 = dt * dt, denX = 4.0 * mL + kL * dt2;
    const double denV = 2.0 * mL + b * dt;
    std::array<double, 7> s{_x, _v, _q1, _q2, _pr1, _pr2, _f};
    for (int iter = 1; iter <= 2; ++iter) {
        const double x = s[0], v = s[1], q1 = s[2], q2 = s[3], p1 = s[4], p2 = s[5], f = s[6];
        const double frArg = bfc * mL * v / dt;
        const double fr = limit(frArg, -fc, fc), dfr = bfc * mL * dxLimit(frArg, -fc, fc) / dt;
        const double G = f - A1 * p1 + A2 * p2;
        const double a = -(dt2 * (G + b * v + fr)) / denX - _d11 - _d12;
        const double aLim = limit(a, xmin, xmax);
        const double dA = dxLimit(a, xmin, xmax), dALim = dxLimit(aLim, xmin, xmax);
        const double port1 = c1 + q1 * Zc1, port2 = c2 + q2 * Zc2;
        std::array<double, 7> F{
            x - aLim,
            v - dALim * (-(dt * (G + kL * x + fr)) / denV - _d21),
            Cip * (p1 - p2) + q1 + A1 * v,
            Cip * (-p1 + p2) + q2 - A2 * v,
            p1 - std::max(port1, 0.0),
            p2 - std::max(port2, 0.0),
            -cm + f - v * Zcm,
        };
        const double kx = dt2 * dA / denX, kv = dt * dALim / denV;
        NewtonMatrix<7> J{};
        J[0] = {1.0, kx * (b + dfr), 0.0, 0.0, -A1 * kx, A2 * kx, kx};
        J[1] = {kL * kv, 1.0 + dfr * kv, 0.0, 0.0, -A1 * kv, A2 * kv, kv};
        J[2] = {0.0, A1, 1.0, 0.0, Cip, -Cip, 0.0};
        J[3] = {0.0, -A2, 0.0, 1.0, -Cip, Cip, 0.0};
        J[4] = {0.0, 0.0, -(Zc1 * dxLowLimit(port1, 0.0)), 0.0, 1.0, 0.0, 0.0};
        J[5] = {0.0, 0.0, 0.0, -(Zc2 * dxLowLimit(port2, 0.0)), 0.0, 1.0, 0.0};
        J[6] = {0.0, -Zcm, 0.0, 0.0, 0.0, 0.0, 1.0};
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
    }
    _x = s[0];
    _v = s[1];
    _q1 = s[2];
    _q2 = s[3];
    _pr1 = s[4];
    _pr2 = s[5];
    _f = s[6];
    _d12 = _d12Newest; // the x integrator reaches two steps back
    updateDelayed();
    _p1.p() = _pr1;
    _p1.q() = _q1;
    _p2.p() = _pr2;
    _p2.q() = _q2;
    _pm.f() = _f;
    _pm.x() = _x;
    _pm.v() = _v;
    _pm.me() = _me; // as Hopsan: the start value, written back every step
}

} // namespace koppla::tlm
