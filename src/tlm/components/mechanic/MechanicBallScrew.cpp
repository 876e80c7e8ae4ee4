#include "tlm/components/mechanic/MechanicBallScrew.hpp"

#include <numbers>

namespace koppla::tlm {

void MechanicBallScrew::configure(Configurator& c) {
    c.description("Ball screw with forward and reverse efficiency: translational P1, rotational "
                  "P2 with inertia, Q-type");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.input("L", "Screw Lead", "m", 0.001, _L);
    c.input("ny", "Screw Efficiency", "-", 0.9, _ny);
    c.input("ny2", "Reverse Efficiency", "-", 0.8, _ny2);
    c.input("J", "Moment of Inertia", "kgm^2", 1.0, _J);
    c.input("B", "Viscous Friction", "Nms/rad", 10.0, _B);
    c.constant("k", "Spring Coefficient", "Nm/rad", 0.0, _k);
}

// As in Hopsan the filter and the angle start from zero, and P1's equivalent mass is J g.
void MechanicBallScrew::initialize() {
    if (!(_J() > 0.0)) fail("J must be positive, got {}", _J());
    const double num[3] = {0.0, 1.0, 0.0};
    const double den[3] = {_k, _B(), _J()};
    _filterW.initialize(_timestep, num, den, 0.0, 0.0);
    _angle.initialize(_timestep, 0.0, 0.0);
    _p1.me() = _J() * (_L() / (2.0 * std::numbers::pi * _ny()));
}

// The kinematics use the lossless ratio g0 = L/(2 pi): v1 = -g0 w2, x1 = -g0 a2. The force ratio
// is g = g0/ny (the screw drives the nut) unless the nut side pushes harder,
// g c1 + v1/g0 g^2 Zc1 > c2 + w2 Zc2 (last step's speeds), then g = g0 ny2 (the nut drives the
// screw). With it: J w2' + (B + g^2 Zc1 + Zc2) w2 + k a2 = g c1 - c2, f1 = (g c1 + g^2 Zc1 v1)/g.
void MechanicBallScrew::step(double) {
    const double g0 = _L() / (2.0 * std::numbers::pi), J = _J();
    const double v1Old = _p1.v(), w2Old = _p2.w();
    double g = g0 / _ny();
    double c1 = _p1.c() * g, Zc1 = _p1.Zc() * g * g;
    const double c2 = _p2.c(), Zc2 = _p2.Zc();
    if (c1 + v1Old / g0 * Zc1 > c2 + w2Old * Zc2) {
        g = g0 * _ny2();
        c1 = _p1.c() * g;
        Zc1 = _p1.Zc() * g * g;
    }
    const double den[3] = {_k, _B() + Zc1 + Zc2, J};
    _filterW.setDen(den);
    const double w2 = _filterW.update(c1 - c2);
    const double a2 = _angle.update(w2);
    const double v1 = -w2 * g0;
    _p1.f() = (c1 + Zc1 * v1) / g;
    _p1.x() = -a2 * g0;
    _p1.v() = v1;
    _p1.me() = J * g;
    _p2.T() = c2 + Zc2 * w2;
    _p2.a() = a2;
    _p2.w() = w2;
}

} // namespace koppla::tlm
