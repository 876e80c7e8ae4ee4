#include "tlm/components/mechanic/MechanicTranslationalSpringWithSlack.hpp"

namespace koppla::tlm {

void MechanicTranslationalSpringWithSlack::configure(Configurator& c) {
    c.description("Translational spring with slack (no force when x1 + x2 > 0), C-type");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.input("k", "Spring Coefficient", "N/m", 100.0, _k);
}

// As Hopsan: only Zc is set at the start; the waves start at the node's start forces.
void MechanicTranslationalSpringWithSlack::initialize() {
    if (_k() < 0.0) fail("k must not be negative, got {}", _k());
    _p1.Zc() = _k() * _timestep;
    _p2.Zc() = _k() * _timestep;
}

// Taut (x1 + x2 <= 0): the lossless TLM spring, Zc = k dt, c1 = c2 + 2 Zc v2, c2 = c1 + 2 Zc v1.
// Slack: c = Zc = 0 on both ends, so the spring forgets its waves and restarts from zero force.
void MechanicTranslationalSpringWithSlack::step(double) {
    double c1 = 0.0, c2 = 0.0, Zc = 0.0;
    if (!(_p1.x() + _p2.x() > 0.0)) {
        Zc = _k() * _timestep;
        c1 = _p2.c() + 2.0 * Zc * _p2.v();
        c2 = _p1.c() + 2.0 * Zc * _p1.v();
    }
    _p1.c() = c1;
    _p1.Zc() = Zc;
    _p2.c() = c2;
    _p2.Zc() = Zc;
}

} // namespace koppla::tlm
