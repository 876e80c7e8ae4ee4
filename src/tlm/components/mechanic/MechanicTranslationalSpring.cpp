#include "tlm/components/mechanic/MechanicTranslationalSpring.hpp"

namespace koppla::tlm {

void MechanicTranslationalSpring::configure(Configurator& c) {
    c.description("Translational spring (TLM element): F = k (x1 - x2)");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.input("k", "Spring Coefficient", "N/m", 100.0, _k);
    c.constant("alpha", "Euler-fwd TLM filter, (0<=a<1)", "", 0.0, _alpha);
}

void MechanicTranslationalSpring::initialize() {
    if (!(_alpha >= 0.0 && _alpha < 1.0)) fail("alpha must be in [0, 1), got {}", _alpha);
    if (_k() < 0.0) fail("k must not be negative, got {}", _k());
    const double Zc = impedance(_k(), _alpha, _timestep);
    // Each end starts with the wave that the other end's start force and velocity send.
    _p1.c() = _p2.f() + Zc * _p2.v();
    _p2.c() = _p1.f() + Zc * _p1.v();
    _p1.Zc() = Zc;
    _p2.Zc() = Zc;
}

void MechanicTranslationalSpring::step(double) {
    const double alpha = _alpha;
    const double Zc = impedance(_k(), alpha, _timestep);
    const double c1 = _p1.c(), c2 = _p2.c();
    // c1* = c2 + 2 Zc v2, c2* = c1 + 2 Zc v1, low-pass filtered with alpha.
    _p1.c() = alpha * c1 + (1.0 - alpha) * (c2 + 2.0 * Zc * _p2.v());
    _p2.c() = alpha * c2 + (1.0 - alpha) * (c1 + 2.0 * Zc * _p1.v());
    _p1.Zc() = Zc;
    _p2.Zc() = Zc;
}

} // namespace koppla::tlm
