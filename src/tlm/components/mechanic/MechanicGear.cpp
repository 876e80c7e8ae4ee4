#include "tlm/components/mechanic/MechanicGear.hpp"

#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

namespace koppla::tlm {

void MechanicGear::configure(Configurator& c) {
    c.description("Gear with inertia and friction at its output, Q-type (Hopsan's generated "
                  "equations)");
    c.powerPort("Pmr1", _p1);
    c.powerPort("Pmr2", _p2);
    c.input("gearRatio", "gearing wmr1/wmr2", "", 1.0, _gearRatio);
    // Units as Hopsan declares them (kg and Ns/m for a rotational inertia and damping).
    c.input("Jg", "Equivalent inertia at port 2", "kg", 1.0, _Jg);
    c.input("Bg", "Visc friction coeff. at port 2", "Ns/m", 0.0, _Bg);
    c.input("myfric", "friction. coeff. of gear (at output)", "", 0.01, _myfric);
    c.input("wc", "Friction speed (for numerics)", "rad/s", 1.0, _wc);
}

// The friction torque mu T1 limit((w1 + g w2)/wc, -1, 1) vanishes once w1 = -g w2 holds (from
// the first Newton iteration on), as in Hopsan.
void MechanicGear::updateDelayedParts(double g) {
    const double dt = _timestep, den = 2.0 * _J + _B * dt;
    const double fric = _mu * _T1 * limit((_w1 + g * _w2) / _wcv, -1.0, 1.0);
    _dW = (-(g * dt * _T1) + dt * _T2 - 2.0 * _J * _w2 + _B * dt * _w2 + dt * fric) / den;
    _dA2 = (-2.0 * _a2 - dt * _w2) / 2.0;
    _dA1 = (-2.0 * _a1 + g * dt * _w2) / 2.0;
}

void MechanicGear::initialize() {
    _J = _Jg();
    _B = _Bg();
    _mu = _myfric();
    _wcv = _wc();
    if (!(2.0 * _J + _B * _timestep > 0.0)) fail("Jg must be positive, got {}", _J);
    if (_wcv == 0.0) fail("wc must not be zero");
    _w1 = _p1.w();
    _w2 = _p2.w();
    _a1 = _p1.a();
    _a2 = _p2.a();
    _T1 = _p1.T();
    _T2 = _p2.T();
    updateDelayedParts(_gearRatio());
}

// Jg w2' + Bg w2 = g T1 - T2 - (friction) by the trapezoid, a2' = w2, a1' = -g w2, with the
// TLM boundaries T1 = c1 - g Zc1 w2 (w1 = -g w2) and T2 = c2 + Zc2 w2: five equations, two
// damped Newton iterations from the previous step's solution (Hopsan's generated code).
void MechanicGear::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double g = _gearRatio(), dt = _timestep, den = 2.0 * _J + _B * dt;
    std::array<double, 5> s{_w2, _a2, _a1, _T1, _T2};
    for (int iter = 1; iter <= 2; ++iter) {
        const double w2 = s[0], a2 = s[1], a1 = s[2], T1 = s[3], T2 = s[4];
        const double x = (_w1 + g * w2) / _wcv;
        const double L = limit(x, -1.0, 1.0), dL = dxLimit(x, -1.0, 1.0);
        std::array<double, 5> F{
            w2 + dt * (-(g * T1) + T2 + _mu * T1 * L) / den + _dW,
            a2 - dt * w2 / 2.0 + _dA2,
            a1 + g * dt * w2 / 2.0 + _dA1,
            -c1 + T1 + g * w2 * Zc1,
            -c2 + T2 - w2 * Zc2,
        };
        NewtonMatrix<5> J{};
        J[0] = {1.0 + g * dt * _mu * T1 * dL / (den * _wcv), 0.0, 0.0, dt * (-g + _mu * L) / den,
                dt / den};
        J[1] = {-dt / 2.0, 1.0, 0.0, 0.0, 0.0};
        J[2] = {g * dt / 2.0, 0.0, 1.0, 0.0, 0.0};
        J[3] = {g * Zc1, 0.0, 0.0, 1.0, 0.0};
        J[4] = {-Zc2, 0.0, 0.0, 0.0, 1.0};
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
        _w2 = s[0];
        _w1 = -(g * _w2);
    }
    _a2 = s[1];
    _a1 = s[2];
    _T1 = s[3];
    _T2 = s[4];
    updateDelayedParts(g);
    _p1.T() = _T1;
    _p1.a() = _a1;
    _p1.w() = _w1;
    _p1.Je() = _J / (g * g);
    _p2.T() = _T2;
    _p2.a() = _a2;
    _p2.w() = _w2;
    _p2.Je() = _J;
}

} // namespace koppla::tlm
