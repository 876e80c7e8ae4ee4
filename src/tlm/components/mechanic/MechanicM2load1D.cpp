#include "tlm/components/mechanic/MechanicM2load1D.hpp"

#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

namespace koppla::tlm {

namespace {
enum : std::size_t { V1, V2, V3, X3, VT, XT, F1, F2, F3 };
}

void MechanicM2load1D::configure(Configurator& c) {
    c.description("Two masses sliding against each other over a limited stroke, with dry "
                  "friction, Q-type (Hopsan's generated equations)");
    c.powerPort("Pm1", _p1);
    c.powerPort("Pm2", _p2);
    c.powerPort("Pm3", _p3);
    c.input("m1", "Inertia1", "kg", 1000.0, _m1);
    c.input("m2", "Inertia2", "kg", 1000.0, _m2);
    c.input("bL", "Visc. friction coeff.", "Ns/m", 10.0, _bL); // declared, not used (Hopsan)
    c.input("fc", "Dry friction (+/-)", "N", 10.0, _fc);
    c.input("bfc", "Numerical friction factor.", "", 1.0, _bfc);
    c.input("xpmin", "Limitation on stroke xp (-x3)", "m", 0.0, _xpmin);
    c.input("xpmax", "Limitation on stroke xp (-x3)", "m", 1.0, _xpmax);
    c.output("vt", "cg speed", "m/s", _vtOut);
    c.output("xt", "cg position", "m", _xtOut);
}

void MechanicM2load1D::updateDelayedParts() {
    const double m1 = _m1(), m2 = _m2(), dt = _timestep, dt2 = dt * dt;
    const auto& s = _s;
    const double Ff = limit((2.0 * _bfc() * m1 * m2 * s[V3]) / ((m1 + m2) * dt), -_fc(), _fc());
    const double G = -(s[F2] * m1) + s[F3] * m1 - s[F1] * m2 + s[F3] * m2 + (m1 + m2) * Ff;
    _d31 = (dt * G - 2.0 * m1 * m2 * s[V3]) / (2.0 * m1 * m2);
    _d41 = (2.0 * dt2 * G - 8.0 * m1 * m2 * s[X3]) / (4.0 * m1 * m2);
    _d42Newest = (dt2 * G + 4.0 * m1 * m2 * s[X3]) / (4.0 * m1 * m2);
    _d51 =
        (-(s[F1] * dt) + s[F2] * dt - 2.0 * m1 * s[VT] - 2.0 * m2 * s[VT]) / (2.0 * m1 + 2.0 * m2);
    _d61 = (-(dt * s[VT]) - 2.0 * s[XT]) / 2.0;
}

// As in Hopsan, one step is taken here, at the start time.
void MechanicM2load1D::initialize() {
    if (!(_m1() > 0.0 && _m2() > 0.0)) fail("m1 and m2 must be positive");
    _s = {_p1.v(),      _p2.v(), _p3.v(), _p3.x(), _vtOut.get(),
          _xtOut.get(), _p1.f(), _p2.f(), _p3.f()};
    _me3 = _p3.me();
    updateDelayedParts();
    _d42 = _d42Newest;
    step(_startTime);
}

// The centre of gravity: (m1 + m2) vt' = f1 - f2, xt' = vt (trapezoid). The stroke x3, limited
// to [-xpmax, -xpmin]: m1 m2 v3' = m2 f1 + m1 f2 - (m1 + m2)(f3 + Ff) with the numerical dry
// friction Ff = limit(2 bfc m1 m2 v3 / ((m1 + m2) dt), -fc, fc) (bilinear double integrator for
// x3, trapezoid for v3). The masses: v1 = -(vt + m2 v3/(m1 + m2)),
// v2 = vt - m1 v3/(m1 + m2). Boundaries f1 = c1 - Zc1 v2 (Hopsan uses v2 here, not v1),
// f2 = c2 + Zc2 v2, f3 = c3 + Zc3 v3. Nine equations, two damped Newton iterations from the
// previous solution (Hopsan's generated code).
void MechanicM2load1D::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double c3 = _p3.c(), Zc3 = _p3.Zc();
    const double m1 = _m1(), m2 = _m2(), fc = _fc(), bfc = _bfc();
    const double lo = -_xpmax(), hi = -_xpmin(), dt = _timestep, dt2 = dt * dt;
    const double M = m1 + m2, mm = m1 * m2;
    auto& s = _s;
    for (int iter = 1; iter <= 2; ++iter) {
        const double uf = (2.0 * bfc * mm * s[V3]) / (M * dt);
        const double Ff = limit(uf, -fc, fc), dFf = dxLimit(uf, -fc, fc);
        const double G = -(s[F2] * m1) + s[F3] * m1 - s[F1] * m2 + s[F3] * m2 + M * Ff;
        const double A = -(dt2 * G) / (4.0 * mm) - _d41 - _d42;
        const double Al = limit(A, lo, hi);
        const double dA = dxLimit(A, lo, hi), dAl = dxLimit(Al, lo, hi);
        std::array<double, 9> F{
            s[V1] + (m1 * s[VT] + m2 * (s[V3] + s[VT])) / M,
            s[V2] + (m1 * s[V3] - m1 * s[VT] - m2 * s[VT]) / M,
            s[V3] - dAl * (-(dt * G) / (2.0 * mm) - _d31),
            s[X3] - Al,
            ((-s[F1] + s[F2]) * dt) / (2.0 * M) + s[VT] + _d51,
            -(dt * s[VT]) / 2.0 + s[XT] + _d61,
            -c1 + s[F1] + s[V2] * Zc1,
            -c2 + s[F2] - s[V2] * Zc2,
            -c3 + s[F3] - s[V3] * Zc3,
        };
        NewtonMatrix<9> J{};
        J[0][V1] = 1.0;
        J[0][V3] = m2 / M;
        J[0][VT] = 1.0;
        J[1][V2] = 1.0;
        J[1][V3] = m1 / M;
        J[1][VT] = (-m1 - m2) / M;
        J[2][V3] = 1.0 + bfc * dFf * dAl;
        J[2][F1] = -(dt * dAl) / (2.0 * m1);
        J[2][F2] = -(dt * dAl) / (2.0 * m2);
        J[2][F3] = (M * dt * dAl) / (2.0 * mm);
        J[3][V3] = (bfc * dt * dFf * dA) / 2.0;
        J[3][X3] = 1.0;
        J[3][F1] = -(dt2 * dA) / (4.0 * m1);
        J[3][F2] = -(dt2 * dA) / (4.0 * m2);
        J[3][F3] = (M * dt2 * dA) / (4.0 * mm);
        J[4][VT] = 1.0;
        J[4][F1] = -dt / (2.0 * M);
        J[4][F2] = dt / (2.0 * M);
        J[5][VT] = -dt / 2.0;
        J[5][XT] = 1.0;
        J[6][V2] = Zc1;
        J[6][F1] = 1.0;
        J[7][V2] = -Zc2;
        J[7][F2] = 1.0;
        J[8][V3] = -Zc3;
        J[8][F3] = 1.0;
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
    }
    const double x1 = -((m2 * s[X3] + M * s[XT]) / M);
    const double x2 = -((m1 * s[X3] - M * s[XT]) / M);
    _d42 = _d42Newest; // before the new parts: two steps back
    updateDelayedParts();
    _p1.f() = s[F1];
    _p1.x() = x1;
    _p1.v() = s[V1];
    _p1.me() = m1;
    _p2.f() = s[F2];
    _p2.x() = x2;
    _p2.v() = s[V2];
    _p2.me() = m2;
    _p3.f() = s[F3];
    _p3.x() = s[X3];
    _p3.v() = s[V3];
    _p3.me() = _me3;
    _vtOut.set(s[VT]);
    _xtOut.set(s[XT]);
}

} // namespace koppla::tlm
