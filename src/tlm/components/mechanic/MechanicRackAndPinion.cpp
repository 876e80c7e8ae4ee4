#include "tlm/components/mechanic/MechanicRackAndPinion.hpp"

namespace koppla::tlm {

void MechanicRackAndPinion::configure(Configurator& c) {
    c.description("Rack and pinion: translational P1, rotational P2 with inertia, Q-type");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.input("omega", "Gear ratio", "m/rad", 1.0, _omega);
    c.input("J", "Moment of Inertia", "kgm^2", 1.0, _J);
    c.input("B", "Viscous Friction", "Nms/rad", 10.0, _B);
    c.constant("k", "Spring Coefficient", "Nm/rad", 0.0, _k);
}

// As in Hopsan the filter and the angle start from zero (the start angle, speed and rack
// position are not used), and P1's equivalent mass is written as J omega.
void MechanicRackAndPinion::initialize() {
    if (!(_J() > 0.0)) fail("J must be positive, got {}", _J());
    const double num[3] = {0.0, 1.0, 0.0};
    const double den[3] = {_k, _B(), _J()};
    _filterW.initialize(_timestep, num, den, 0.0, 0.0);
    _angle.initialize(_timestep, 0.0, 0.0);
    _p1.me() = _J() * _omega();
}

// J w2' + (B + g^2 Zc1 + Zc2) w2 + k a2 = g c1 - c2 (g = omega, the rack's force seen on the
// pinion), v1 = -g w2, x1 = -g a2. Hopsan writes f1 = c1 - g^2 Zc1 w2 (its boundary with the
// scaled impedance and v1), which differs from c1 + Zc1 v1 unless g = 1 or Zc1 = 0; kept.
void MechanicRackAndPinion::step(double) {
    const double g = _omega(), J = _J();
    const double c1 = _p1.c() * g, Zc1 = _p1.Zc() * (g * g), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double den[3] = {_k, _B() + Zc1 + Zc2, J};
    _filterW.setDen(den);
    const double w2 = _filterW.update(c1 - c2);
    const double v1 = -w2 * g;
    const double a2 = _angle.update(w2);
    _p1.f() = (c1 + Zc1 * v1) / g;
    _p1.x() = -a2 * g;
    _p1.v() = v1;
    _p1.me() = J * g;
    _p2.T() = c2 + Zc2 * w2;
    _p2.a() = a2;
    _p2.w() = w2;
}

} // namespace koppla::tlm
