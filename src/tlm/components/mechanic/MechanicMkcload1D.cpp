#include "tlm/components/mechanic/MechanicMkcload1D.hpp"

#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

namespace koppla::tlm {

void MechanicMkcload1D::configure(Configurator& c) {
    c.description("Mass-spring-damper load with dry friction and stroke limits, Q-type (Hopsan's "
                  "generated equations)");
    c.powerPort("Pm1", _p1);
    c.powerPort("Pm2", _p2);
    c.input("mL", "Inertia", "kg", 1000.0, _mL);
    c.input("bL", "Visc. friction coeff.", "Ns/m", 10.0, _bL);
    c.input("kL", "Spring constant", "N/m", 10.0, _kL);
    c.input("fc", "Dry friction (+/-)", "N", 10.0, _fc);
    c.input("bfc", "Numerical friction factor.", "", 1.0, _bfc);
    c.input("xmin", "Limitation on stroke", "m", 0.0, _xmin);
    c.input("xmax", "Limitation on stroke", "m", 1.0, _xmax);
    c.output("fs", "Spring force", "N", _fs, 1000.0);
}

void MechanicMkcload1D::updateDelayedParts() {
    const double mL = _mL(), bL = _bL(), kL = _kL(), dt = _timestep, dt2 = dt * dt;
    const double Ff = limit((_bfc() * mL * _v2) / dt, -_fc(), _fc());
    const double D = 4.0 * mL + 2.0 * bL * dt + kL * dt2;
    _d11 = (-2.0 * _f1 * dt2 + 2.0 * _f2 * dt2 - 8.0 * mL * _x2 + 2.0 * kL * dt2 * _x2 +
            2.0 * dt2 * Ff) /
           D;
    _d12Newest = (-(_f1 * dt2) + _f2 * dt2 + 4.0 * mL * _x2 - 2.0 * bL * dt * _x2 + kL * dt2 * _x2 +
                  dt2 * Ff) /
                 D;
    _d21 = (-(_f1 * dt) + _f2 * dt - 2.0 * mL * _v2 + bL * dt * _v2 + kL * dt * _x2 + dt * Ff) /
           (2.0 * mL + bL * dt);
}

void MechanicMkcload1D::initialize() {
    if (!(_mL() > 0.0)) fail("mL must be positive, got {}", _mL());
    _x2 = _p2.x();
    _v2 = _p2.v();
    _f1 = _p1.f();
    _f2 = _p2.f();
    updateDelayedParts();
    _d12 = _d12Newest;
}

// mL x2'' + bL x2' + kL x2 = f1 - f2 - Ff with the numerical dry friction
// Ff = limit(bfc mL v2 / dt, -fc, fc) (a damper that stops the load within a step, bounded by
// fc), x2 limited to [xmin, xmax], f1 = c1 - Zc1 v2, f2 = c2 + Zc2 v2: four equations, two
// damped Newton iterations from the previous solution (Hopsan's generated code; x2 by the
// bilinear double integrator whose part reaches two steps back, v2 by the trapezoid).
void MechanicMkcload1D::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double mL = _mL(), bL = _bL(), kL = _kL(), fc = _fc(), bfc = _bfc();
    const double xmin = _xmin(), xmax = _xmax(), dt = _timestep, dt2 = dt * dt;
    const double D = 4.0 * mL + dt * (2.0 * bL + kL * dt), Dv = 2.0 * mL + bL * dt;
    std::array<double, 4> s{_x2, _v2, _f1, _f2};
    for (int iter = 1; iter <= 2; ++iter) {
        const double x2 = s[0], v2 = s[1], f1 = s[2], f2 = s[3];
        const double uf = (bfc * mL * v2) / dt;
        const double Ff = limit(uf, -fc, fc), dFf = dxLimit(uf, -fc, fc);
        const double A = -((dt2 * (-f1 + f2 + Ff)) / D) - _d11 - _d12;
        const double Alim = limit(A, xmin, xmax);
        const double dA = dxLimit(A, xmin, xmax), dAl = dxLimit(Alim, xmin, xmax);
        std::array<double, 4> F{
            x2 - Alim,
            v2 - dAl * (-((dt * (-f1 + f2 + kL * x2 + Ff)) / Dv) - _d21),
            -c1 + f1 + v2 * Zc1,
            -c2 + f2 - v2 * Zc2,
        };
        NewtonMatrix<4> J{};
        J[0] = {1.0, (bfc * mL * dt * dFf * dA) / D, -((dt2 * dA) / D), (dt2 * dA) / D};
        J[1] = {(kL * dt * dAl) / Dv, 1.0 + (bfc * mL * dFf * dAl) / Dv, -((dt * dAl) / Dv),
                (dt * dAl) / Dv};
        J[2] = {0.0, Zc1, 1.0, 0.0};
        J[3] = {0.0, -Zc2, 0.0, 1.0};
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
    }
    _x2 = s[0];
    _v2 = s[1];
    _f1 = s[2];
    _f2 = s[3];
    _d12 = _d12Newest; // before the new parts: two steps back
    updateDelayedParts();
    _p1.f() = _f1;
    _p1.x() = -_x2;
    _p1.v() = -_v2;
    _p1.me() = mL;
    _p2.f() = _f2;
    _p2.x() = _x2;
    _p2.v() = _v2;
    _p2.me() = mL;
    _fs.set(kL * _x2);
}

} // namespace koppla::tlm
