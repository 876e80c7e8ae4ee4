#include "tlm/components/mechanic/MechanicPulley.hpp"

namespace koppla::tlm {

void MechanicPulley::configure(Configurator& c) {
    c.description("Movable pulley: the rope end P1 moves twice as far as the pulley P2, Q-type");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.constant("m", "Inertia", "kg", 1.0, _m);
    // Hopsan declares B with the unit Nms/rad although it is a translational damping (Ns/m).
    c.input("B", "Viscous Friction", "Nms/rad", 10.0, _B);
}

void MechanicPulley::initialize() {
    if (!(_m > 0.0)) fail("m must be positive, got {}", _m);
    const double B = _B();
    // The pulley starts where the rope end says: x2 = -x1/2, v2 = -v1/2 (P2's own start state
    // is not used, as in Hopsan); the filters' input starts as 2 f1 - f2.
    const double u = 2.0 * _p1.f() - _p2.f();
    const double x2 = -_p1.x() / 2.0, v2 = -_p1.v() / 2.0;
    const double numX[3] = {1.0, 0.0, 0.0};
    const double denX[3] = {0.0, B, _m};
    const double numV[2] = {1.0, 0.0};
    const double denV[2] = {B, _m};
    _filterX.initialize(_timestep, numX, denX, u, x2, -kHuge, kHuge, v2);
    _filterV.initialize(_timestep, numV, denV, u, v2);
    _p1.me() = _m;
    _p2.me() = _m;
}

void MechanicPulley::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double b = _B() + 4.0 * Zc1 + Zc2;
    const double denX[3] = {0.0, b, _m};
    const double denV[2] = {b, _m};
    _filterX.setDen(denX);
    _filterV.setDen(denV);
    const double u = 2.0 * c1 - c2;
    const double x2 = _filterX.update(u);
    const double v2 = _filterV.update(u);
    const double v1 = -2.0 * v2;
    _p1.f() = c1 + Zc1 * v1;
    _p1.x() = -2.0 * x2;
    _p1.v() = v1;
    _p2.f() = c2 + Zc2 * v2;
    _p2.x() = x2;
    _p2.v() = v2;
}

} // namespace koppla::tlm
