#include "tlm/components/electric/ElectricCSource.hpp"

namespace koppla::tlm {

void ElectricCSource::configure(Configurator& c) {
    c.description("Electric C-type source: c and Zc of the port from the inputs in_c, in_z");
    c.input("in_c", "Wave variable input", "V", 0.0, _c);
    c.input("in_z", "Char. impedance variable input", "N s/m", 0.0, _Zc); // Hopsan's unit string
    c.powerPort("P1", _p1);
}

void ElectricCSource::initialize() {
    step(_startTime);
}

void ElectricCSource::step(double) {
    _p1.c() = _c();
    _p1.Zc() = _Zc();
}

} // namespace koppla::tlm
