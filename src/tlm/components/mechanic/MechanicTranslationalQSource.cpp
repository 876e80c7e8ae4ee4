#include "tlm/components/mechanic/MechanicTranslationalQSource.hpp"

namespace koppla::tlm {

void MechanicTranslationalQSource::configure(Configurator& c) {
    c.description("Translational Q-type source: f, v, x and me from signals");
    c.input("in_f", "Force variable input", "N", 0.0, _f);
    c.input("in_v", "Velocity variable input", "m/s", 0.0, _v);
    c.input("in_x", "Position variable input", "m", 0.0, _x);
    c.input("in_em", "Equivalent mass variable input", "kg", 1.0, _me);
    c.powerPort("P1", _p1);
}

// As in Hopsan the values are written as given: the force does not follow the TLM boundary
// f = c + Zc v (the source imposes both, for coupling to an external solver).
void MechanicTranslationalQSource::step(double) {
    _p1.f() = _f();
    _p1.v() = _v();
    _p1.x() = _x();
    _p1.me() = _me();
}

} // namespace koppla::tlm
