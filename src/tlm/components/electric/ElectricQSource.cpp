#include "tlm/components/electric/ElectricQSource.hpp"

namespace koppla::tlm {

void ElectricQSource::configure(Configurator& c) {
    c.description("Electric Q-type source: U and I of the port from the inputs in_u, in_i");
    c.input("in_u", "Voltage variable input", "V", 0.0, _u);
    c.input("in_i", "Current variable input", "A", 0.0, _i);
    c.powerPort("P1", _p1);
}

void ElectricQSource::initialize() {
    step(_startTime);
}

void ElectricQSource::step(double) {
    _p1.U() = _u();
    _p1.I() = _i();
}

} // namespace koppla::tlm
