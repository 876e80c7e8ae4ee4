#include "tlm/components/mechanic/MechanicM3load1D.hpp"

#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

#include <string>

namespace koppla::tlm {

namespace {
enum : std::size_t { V1, V2, V3, X1, X2, X3, F1, F2, F3 };
}

void MechanicM3load1D::configure(Configurator& c) {
    c.description("Three masses (M2 and M3 sliding on M1) with viscous and dry friction and "
                  "stroke limits, Q-type (Hopsan's generated equations)");
    c.powerPort("Pm1", _pm[0]);
    c.powerPort("Pm2", _pm[1]);
    c.powerPort("Pm3", _pm[2]);
    c.input("m1FrictionCoulomb", "Dry friction between M1 and inertial frame of reference (+/-)",
            "N", 10.0, _fc1);
    c.input("m2FrictionCoulomb", "Dry friction between M2 and inertial frame of reference (+/-)",
            "N", 10.0, _fc2);
    c.input("m3FrictionCoulomb", "Dry friction between M3 and inertial frame of reference (+/-)",
            "N", 10.0, _fc3);
    c.input("m12FrictionCoulomb", "Dry friction between M1 and M2 (+/-)", "N", 10.0, _fc12);
    c.input("m13FrictionCoulomb", "Dry friction between M1 and M3 (+/-)", "N", 10.0, _fc13);
    c.input("m1Mass", "Inertia of M1", "kg", 10.0, _m1);
    c.input("m2Mass", "Inertia of M2", "kg", 1.0, _m2);
    c.input("m3Mass", "Inertia of M3", "kg", 1.0, _m3);
    c.input("m1FrictionViscousCoeff",
            "Visc. friction coeff. between M1 and inertial frame of reference", "Ns/m", 10.0, _b1);
    c.input("m2FrictionViscousCoeff",
            "Visc. friction coeff. between M2 and inertial frame of reference", "Ns/m", 10.0, _b2);
    c.input("m3FrictionViscousCoeff",
            "Visc. friction coeff. between M3 and inertial frame of reference", "Ns/m", 10.0, _b3);
    c.input("m12FrictionViscousCoeff", "Visc. friction coeff. between M1 and M2", "Ns/m", 10.0,
            _b12);
    c.input("m13FrictionViscousCoeff", "Visc. friction coeff. between M1 and M3", "Ns/m", 10.0,
            _b13);
    c.input("bfc", "Numerical friction factor.", "", 1.0, _bfc);
    for (int i = 0; i < 3; ++i) {
        const std::string m = "m" + std::to_string(i + 1), M = "M" + std::to_string(i + 1);
        c.input(m + "PositionLimitNeg", "Limitation on stroke " + M, "m", -1000.0, _lo[i]);
        c.input(m + "PositionLimitPos", "Limitation on stroke " + M, "m", 1000.0, _hi[i]);
        c.input(m + "PositionOffset", "Offset for the position output of " + M, "m", 0.0,
                _offset[i]);
        c.input(m + "Direction", "Direction 1 / -1 for the outputs of " + M, "1", 1.0,
                _direction[i]);
    }
    for (int i = 0; i < 3; ++i) {
        const std::string m = "m" + std::to_string(i + 1), M = "M" + std::to_string(i + 1);
        c.output(m + "Position", "Position of " + M, "m", _position[i]);
    }
    for (int i = 0; i < 3; ++i) {
        const std::string m = "m" + std::to_string(i + 1), M = "M" + std::to_string(i + 1);
        c.output(m + "Velocity", "Velocity of " + M, "m/s", _velocity[i]);
    }
    for (int i = 0; i < 3; ++i) {
        const std::string m = "m" + std::to_string(i + 1), M = "M" + std::to_string(i + 1);
        c.output(m + "FrictionForce",
                 "friction force between " + M + " and inertial frame of reference", "N",
                 _friction[i]);
    }
    c.output("m12FrictionForce", "friction force between M1 and M2", "N", _friction12);
    c.output("m13FrictionForce", "friction force between M1 and M3", "N", _friction13);
}

MechanicM3load1D::Params MechanicM3load1D::params() const {
    Params p{};
    p.m[0] = _m1();
    p.m[1] = _m2();
    p.m[2] = _m3();
    p.b[0] = _b1();
    p.b[1] = _b2();
    p.b[2] = _b3();
    p.fc[0] = _fc1();
    p.fc[1] = _fc2();
    p.fc[2] = _fc3();
    p.b12 = _b12();
    p.b13 = _b13();
    p.fc12 = _fc12();
    p.fc13 = _fc13();
    p.bfc = _bfc();
    for (int i = 0; i < 3; ++i) {
        p.lo[i] = _lo[i]();
        p.hi[i] = _hi[i]();
    }
    return p;
}

// The numerical dry friction: dampers 2 bfc m/dt (2 bfc m1 m2/((m1 + m2) dt) between two masses)
// limited to the friction forces.
MechanicM3load1D::Frictions MechanicM3load1D::frictions(const Params& p,
                                                        const std::array<double, 9>& s) const {
    const double dt = _timestep, bfc = p.bfc, m1 = p.m[0], m2 = p.m[1], m3 = p.m[2];
    return {limit((-2.0 * bfc * m1 * s[V1]) / dt, -p.fc[0], p.fc[0]),
            limit((-2.0 * bfc * m2 * s[V2]) / dt, -p.fc[1], p.fc[1]),
            limit((-2.0 * bfc * m3 * s[V3]) / dt, -p.fc[2], p.fc[2]),
            limit((-2.0 * bfc * m1 * m2 * (s[V1] - s[V2])) / ((m1 + m2) * dt), -p.fc12, p.fc12),
            limit((-2.0 * bfc * m1 * m3 * (s[V1] - s[V3])) / ((m1 + m3) * dt), -p.fc13, p.fc13)};
}

void MechanicM3load1D::updateDelayedParts(const Params& p) {
    const double dt = _timestep, m1 = p.m[0], m2 = p.m[1], m3 = p.m[2];
    const double b1 = p.b[0], b2 = p.b[1], b3 = p.b[2], b12 = p.b12, b13 = p.b13;
    const auto& s = _s;
    const Frictions f = frictions(p, s);
    _d[0] = (s[F1] * dt - 2.0 * m1 * s[V1] + b12 * dt * s[V1] + b13 * dt * s[V1] + b1 * dt * s[V1] -
             b12 * dt * s[V2] - b13 * dt * s[V3] - dt * f.F1 - dt * f.F12 - dt * f.F13) /
            (2.0 * m1 + b12 * dt + b13 * dt + b1 * dt);
    _d[1] = (s[F2] * dt - b12 * dt * s[V1] - 2.0 * m2 * s[V2] + b12 * dt * s[V2] + b2 * dt * s[V2] +
             dt * f.F12 - dt * f.F2) /
            (2.0 * m2 + b12 * dt + b2 * dt);
    _d[2] = (s[F3] * dt - b13 * dt * s[V1] - 2.0 * m3 * s[V3] + b13 * dt * s[V3] + b3 * dt * s[V3] +
             dt * f.F13 - dt * f.F3) /
            (2.0 * m3 + b13 * dt + b3 * dt);
    for (std::size_t i = 0; i < 3; ++i) _d[3 + i] = (-(dt * s[V1 + i]) - 2.0 * s[X1 + i]) / 2.0;
}

void MechanicM3load1D::initialize() {
    const Params p = params();
    if (!(p.m[0] > 0.0 && p.m[1] > 0.0 && p.m[2] > 0.0)) fail("the masses must be positive");
    for (std::size_t i = 0; i < 3; ++i) {
        _s[V1 + i] = _pm[i].v();
        _s[X1 + i] = _pm[i].x();
        _s[F1 + i] = _pm[i].f();
    }
    updateDelayedParts(p);
}

// Mass i: m_i v_i' = -f_i - b_i v_i + (friction forces), v_i by the trapezoid, x_i = integral of
// v_i limited to its stroke, f_i = c_i + Zc_i v_i (Hopsan's generated equations):
//   m1 v1' = -f1 - b1 v1 - b12 (v1 - v2) - b13 (v1 - v3) + F1 + F12 + F13,
//   m2 v2' = -f2 - b2 v2 - b12 (v2 - v1) + F2 - F12,   m3 likewise with 13,
// the F's the numerical dry frictions (frictions()); nine equations, two damped Newton
// iterations from the previous solution.
void MechanicM3load1D::step(double) {
    const Params p = params();
    const double dt = _timestep, bfc = p.bfc, m1 = p.m[0], m2 = p.m[1], m3 = p.m[2];
    const double b1 = p.b[0], b2 = p.b[1], b3 = p.b[2], b12 = p.b12, b13 = p.b13;
    const double D1 = 2.0 * m1 + (b12 + b13 + b1) * dt, D2 = 2.0 * m2 + (b12 + b2) * dt;
    const double D3 = 2.0 * m3 + (b13 + b3) * dt;
    const double k12 = (2.0 * bfc * m1 * m2) / ((m1 + m2) * dt);
    const double k13 = (2.0 * bfc * m1 * m3) / ((m1 + m3) * dt);
    auto& s = _s;
    for (int iter = 1; iter <= 2; ++iter) {
        const Frictions f = frictions(p, s);
        // Derivatives of the limiters (1 inside, 1e-9 at a limit).
        const double d1 = dxLimit((-2.0 * bfc * m1 * s[V1]) / dt, -p.fc[0], p.fc[0]);
        const double d2 = dxLimit((-2.0 * bfc * m2 * s[V2]) / dt, -p.fc[1], p.fc[1]);
        const double d3 = dxLimit((-2.0 * bfc * m3 * s[V3]) / dt, -p.fc[2], p.fc[2]);
        const double d12 =
            dxLimit((-2.0 * bfc * m1 * m2 * (s[V1] - s[V2])) / ((m1 + m2) * dt), -p.fc12, p.fc12);
        const double d13 =
            dxLimit((-2.0 * bfc * m1 * m3 * (s[V1] - s[V3])) / ((m1 + m3) * dt), -p.fc13, p.fc13);
        double X[3], L[3], dX[3], dL[3];
        for (std::size_t i = 0; i < 3; ++i) {
            X[i] = (dt * s[V1 + i]) / 2.0 - _d[3 + i];
            L[i] = limit(X[i], p.lo[i], p.hi[i]);
            dX[i] = dxLimit(X[i], p.lo[i], p.hi[i]);
            dL[i] = dxLimit(L[i], p.lo[i], p.hi[i]);
        }
        std::array<double, 9> F{
            s[V1] -
                dL[0] * ((dt * (-s[F1] + b12 * s[V2] + b13 * s[V3] + f.F1 + f.F12 + f.F13)) / D1 -
                         _d[0]),
            s[V2] - dL[1] * (-((dt * (s[F2] - b12 * s[V1] + f.F12 - f.F2)) / D2) - _d[1]),
            s[V3] - dL[2] * (-((dt * (s[F3] - b13 * s[V1] + f.F13 - f.F3)) / D3) - _d[2]),
            s[X1] - L[0],
            s[X2] - L[1],
            s[X3] - L[2],
            -_pm[0].c() + s[F1] - s[V1] * _pm[0].Zc(),
            -_pm[1].c() + s[F2] - s[V2] * _pm[1].Zc(),
            -_pm[2].c() + s[F3] - s[V3] * _pm[2].Zc(),
        };
        NewtonMatrix<9> J{};
        J[0][V1] = 1.0 - (dt * ((-2.0 * bfc * m1 * d1) / dt - k12 * d12 - k13 * d13) * dL[0]) / D1;
        J[0][V2] = -((dt * (b12 + k12 * d12) * dL[0]) / D1);
        J[0][V3] = -((dt * (b13 + k13 * d13) * dL[0]) / D1);
        J[0][F1] = (dt * dL[0]) / D1;
        J[1][V1] = (dt * (-b12 - k12 * d12) * dL[1]) / D2;
        J[1][V2] = 1.0 + (dt * (k12 * d12 + (2.0 * bfc * m2 * d2) / dt) * dL[1]) / D2;
        J[1][F2] = (dt * dL[1]) / D2;
        J[2][V1] = (dt * (-b13 - k13 * d13) * dL[2]) / D3;
        J[2][V3] = 1.0 + (dt * (k13 * d13 + (2.0 * bfc * m3 * d3) / dt) * dL[2]) / D3;
        J[2][F3] = (dt * dL[2]) / D3;
        for (std::size_t i = 0; i < 3; ++i) {
            J[3 + i][V1 + i] = -(dt * dX[i]) / 2.0;
            J[3 + i][X1 + i] = 1.0;
            J[6 + i][V1 + i] = -_pm[i].Zc();
            J[6 + i][F1 + i] = 1.0;
        }
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
    }
    updateDelayedParts(p);
    const Frictions f = frictions(p, s);
    for (std::size_t i = 0; i < 3; ++i) {
        _pm[i].f() = s[F1 + i];
        _pm[i].x() = s[X1 + i];
        _pm[i].v() = s[V1 + i];
        _pm[i].me() = p.m[i];
        const double dir = _direction[i]();
        _position[i].set(_offset[i]() - dir * s[X1 + i]);
        _velocity[i].set(-(dir * s[V1 + i]));
    }
    _friction[0].set(_direction[0]() * (b1 * s[V1] - f.F1));
    _friction[1].set(_direction[1]() * (b2 * s[V2] - f.F2));
    _friction[2].set(_direction[2]() * (b3 * s[V3] - f.F3));
    _friction12.set(-(b12 * (s[V1] - s[V2])) + f.F12);
    _friction13.set(-(b13 * (s[V1] - s[V3])) + f.F13);
}

} // namespace koppla::tlm
