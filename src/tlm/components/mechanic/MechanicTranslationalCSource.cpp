#include "tlm/components/mechanic/MechanicTranslationalCSource.hpp"

namespace koppla::tlm {

void MechanicTranslationalCSource::configure(Configurator& c) {
    c.description("Translational C-type source: c and Zc from signals");
    c.input("in_c", "Wave variable input", "N", 0.0, _c);
    c.input("in_z", "Char. impedance variable input", "N s/m", 0.0, _Zc);
    c.powerPort("P1", _p1);
}

void MechanicTranslationalCSource::step(double) {
    _p1.c() = _c();
    _p1.Zc() = _Zc();
}

} // namespace koppla::tlm
