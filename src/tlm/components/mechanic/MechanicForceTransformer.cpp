#include "tlm/components/mechanic/MechanicForceTransformer.hpp"

namespace koppla::tlm {

void MechanicForceTransformer::configure(Configurator& c) {
    c.description("Force source: sets the wave variable to F with zero impedance");
    c.input("F", "Generated force", "N", 0.0, _F);
    c.powerPort("P1", _p1);
    c.disableStartValue("P1", mech::f);
    c.startValue("P1", mech::Zc, 0.0);
    c.disableStartValue("P1", mech::Zc);
}

void MechanicForceTransformer::initialize() {
    _p1.f() = _F();
    // As Hopsan: a non-zero start wave variable is kept for the first step.
    if (_p1.c() == 0.0) _p1.c() = _F();
}

void MechanicForceTransformer::step(double) {
    _p1.c() = _F();
}

} // namespace koppla::tlm
