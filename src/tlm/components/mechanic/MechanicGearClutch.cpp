#include "tlm/components/mechanic/MechanicGearClutch.hpp"

#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

namespace koppla::tlm {

void MechanicGearClutch::configure(Configurator& c) {
    c.description("Gear with inertia at its output and a torque-limiting clutch at its input, "
                  "Q-type (Hopsan's generated equations)");
    c.powerPort("Pmr1", _p1);
    c.powerPort("Pmr2", _p2);
    c.input("gearRatio", "gearing wmr1/wmr2", "", 1.0, _gearRatio);
    c.input("tmax", "Max torque", "Nm", 500.0, _tmax);
    // Units as Hopsan declares them; myfric and wc are declared but not used (Hopsan).
    c.input("Jg", "Equivalent inertia at port 2", "kg", 1.0, _Jg);
    c.input("Bg", "Visc friction coeff. at port 2", "Ns/m", 0.0, _Bg);
    c.input("myfric", "friction. coeff. of gear (at output)", "", 0.01, _myfric);
    c.input("wc", "Friction speed (for numerics)", "rad/s", 1.0, _wc);
}

void MechanicGearClutch::updateDelayedParts(double g) {
    const double dt = _timestep, den = 2.0 * _J + _B * dt;
    _dW = (-(g * dt * _T1) - dt * _T2 - 2.0 * _J * _w2 + _B * dt * _w2) / den;
    _dA2 = (-2.0 * _a2 - dt * _w2) / 2.0;
    _dA1 = (-2.0 * _a1 + g * dt * _w2) / 2.0;
}

void MechanicGearClutch::initialize() {
    _J = _Jg();
    _B = _Bg();
    if (!(2.0 * _J + _B * _timestep > 0.0)) fail("Jg must be positive, got {}", _J);
    _w1 = _p1.w();
    _w2 = _p2.w();
    _a1 = _p1.a();
    _a2 = _p2.a();
    _T1 = _p1.T();
    _T2 = _p2.T();
    updateDelayedParts(_gearRatio());
}

// Jg w2' + Bg w2 = g T1 + T2 by the trapezoid (Hopsan's sign of T2: the output torque drives
// the inertia), a2' = w2, a1' = -g w2 (the angle follows the gear, not the slip), the clutch
// T1 = limit(c1 - g Zc1 w2, -tmax, tmax) and P1's speed from its own boundary,
// w1 = (T1 - c1) / Zc1 (= -g w2 while the clutch holds), T2 = c2 + Zc2 w2: six equations, two
// damped Newton iterations from the previous step's solution (Hopsan's generated code).
void MechanicGearClutch::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    if (Zc1 == 0.0)
        fail("port Pmr1 needs a characteristic impedance Zc > 0 (connect a shaft or spring)");
    const double g = _gearRatio(), tmax = _tmax(), dt = _timestep, den = 2.0 * _J + _B * dt;
    std::array<double, 6> s{_w2, _a2, _a1, _T1, _w1, _T2};
    for (int iter = 1; iter <= 2; ++iter) {
        const double w2 = s[0], a2 = s[1], a1 = s[2], T1 = s[3], w1 = s[4], T2 = s[5];
        const double clutch = c1 - g * w2 * Zc1;
        std::array<double, 6> F{
            -(dt * (g * T1 + T2) / den) + w2 + _dW,
            a2 - dt * w2 / 2.0 + _dA2,
            a1 + g * dt * w2 / 2.0 + _dA1,
            T1 - limit(clutch, -tmax, tmax),
            w1 + (c1 - T1) / Zc1,
            -c2 + T2 - w2 * Zc2,
        };
        NewtonMatrix<6> J{};
        J[0] = {1.0, 0.0, 0.0, -(g * dt / den), 0.0, -(dt / den)};
        J[1] = {-dt / 2.0, 1.0, 0.0, 0.0, 0.0, 0.0};
        J[2] = {g * dt / 2.0, 0.0, 1.0, 0.0, 0.0, 0.0};
        J[3] = {g * Zc1 * dxLimit(clutch, -tmax, tmax), 0.0, 0.0, 1.0, 0.0, 0.0};
        J[4] = {0.0, 0.0, 0.0, -(1.0 / Zc1), 1.0, 0.0};
        J[5] = {-Zc2, 0.0, 0.0, 0.0, 0.0, 1.0};
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
    }
    _w2 = s[0];
    _a2 = s[1];
    _a1 = s[2];
    _T1 = s[3];
    _w1 = s[4];
    _T2 = s[5];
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
