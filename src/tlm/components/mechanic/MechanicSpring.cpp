#include "tlm/components/mechanic/MechanicSpring.hpp"

namespace koppla::tlm {

void MechanicSpring::configure(Configurator& c) {
    c.description("Translational spring with free length and drift correction (TLM element), "
                  "C-type (Hopsan's generated equations)");
    c.powerPort("Pm1", _p1);
    c.powerPort("Pm2", _p2);
    c.input("Ks", "Spring constant", "N/m", 100.0, _Ks);
    c.input("x0", "free length of spring", "m", 0.0, _x0);
    c.input("eps", "Num drift remove coeff", "", 0.005, _eps);
    c.input("alpha", "numerical damping", "", 0.05, _alpha);
}

// As Hopsan: the waves start from the spring force of the start positions, the filtered waves
// from the start forces, and one step is taken here.
void MechanicSpring::initialize() {
    const double alpha = _alpha();
    if (!(alpha >= 0.0 && alpha < 1.0)) fail("alpha must be in [0, 1), got {}", alpha);
    const double Z = 1.0 / (1.0 - alpha) * _Ks() * _timestep;
    const double F = _Ks() * (-_x0() + _p1.x() + _p2.x());
    _c1 = F - _p1.v() * Z;
    _c2 = F - _p2.v() * Z;
    _c1f = _p1.f();
    _c2f = _p2.f();
    step(_startTime);
}

// Z = Ks dt/(1 - alpha); c1* = c2 + 2 Z v2, c2* = c1 + 2 Z v1, filtered with alpha, and pulled
// towards the force of the positions, Ks (x1 + x2 - x0), by eps times the difference
// (the TLM waves integrate velocities, so rounding would let them drift from the positions).
void MechanicSpring::step(double) {
    const double Ks = _Ks(), alpha = _alpha(), eps = _eps();
    const double Z = 1.0 / (1.0 - alpha) * Ks * _timestep;
    const double c10 = _c2 + 2.0 * _p2.v() * Z;
    const double c20 = _c1 + 2.0 * _p1.v() * Z;
    const double drift = eps * ((_p1.f() + _p2.f()) / 2.0 - Ks * (-_x0() + _p1.x() + _p2.x()));
    _c1f = (1.0 - alpha) * c10 + alpha * _c1f - drift;
    _c2f = (1.0 - alpha) * c20 + alpha * _c2f - drift;
    _c1 = _c1f;
    _c2 = _c2f;
    _p1.c() = _c1;
    _p1.Zc() = Z;
    _p2.c() = _c2;
    _p2.Zc() = Z;
}

} // namespace koppla::tlm
