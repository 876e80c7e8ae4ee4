#include "tlm/components/mechanic/MechanicFixedPosition.hpp"

namespace koppla::tlm {

void MechanicFixedPosition::configure(Configurator& c) {
    c.description("Fixed position: zero velocity, the force equals the arriving wave");
    c.powerPort("Pm1", _pm1);
    c.constant("m_e", "Equivalent Mass", "kg", 1.0, _me);
}

void MechanicFixedPosition::initialize() {
    _pm1.v() = 0.0;
    _pm1.me() = _me;
}

// With v = 0 the TLM boundary f = c + Zc v gives f = c; the position stays at its start value.
void MechanicFixedPosition::step(double) {
    _pm1.f() = _pm1.c();
}

} // namespace koppla::tlm
