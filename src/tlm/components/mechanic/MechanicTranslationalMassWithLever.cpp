#include "tlm/components/mechanic/MechanicTranslationalMassWithLever.hpp"

namespace koppla::tlm {

void MechanicTranslationalMassWithLever::configure(Configurator& c) {
    c.description("Translational mass at the end of a lever, Q-type");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.constant("L_1", "Length", "m", 1.0, _L1);
    c.constant("L_2", "Length", "m", 1.0, _L2);
    c.input("m", "Mass", "kg", 1.0, _m);
    c.input("B", "Viscous Friction", "Ns/m", 10.0, _B);
}

void MechanicTranslationalMassWithLever::initialize() {
    if (_L1 == 0.0) fail("L_1 must not be zero");
    if (!(_m() > 0.0)) fail("m must be positive, got {}", _m());
    _w = (_L1 + _L2) / _L1;
    const double w = _w;
    // As in Hopsan, P2's start state follows from P1's (x2 = -w x1, v2 = -w v1); P2's own start
    // position and velocity are overwritten.
    const double x2 = -_p1.x() * w, v2 = -_p1.v() * w;
    _integrator.initialize(_timestep, 0.0, (_p1.f() - _p2.f()) / _m(), x2, v2);
    _p2.x() = x2;
    _p2.v() = v2;
    // Hopsan writes m w (not m w^2) as P1's equivalent mass; kept.
    _p1.me() = _m() * w;
    _p2.me() = _m();
}

void MechanicTranslationalMassWithLever::step(double) {
    const double w = _w, m = _m();
    const double c1 = _p1.c() / w, Zc1 = _p1.Zc() / (w * w); // P1 seen from the mass
    const double c2 = _p2.c(), Zc2 = _p2.Zc();
    _integrator.setDamping((_B() + Zc1 + Zc2) / m * _timestep);
    _integrator.integrate((c1 - c2) / m);
    const double v2 = _integrator.velocity(), x2 = _integrator.position();
    _p1.f() = (c1 - Zc1 * v2) * w;
    _p1.x() = -x2 / w;
    _p1.v() = -v2 / w;
    _p1.me() = m * w;
    _p2.f() = c2 + Zc2 * v2;
    _p2.x() = x2;
    _p2.v() = v2;
    _p2.me() = m;
}

} // namespace koppla::tlm
