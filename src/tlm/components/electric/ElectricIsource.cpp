#include "tlm/components/electric/ElectricIsource.hpp"

namespace koppla::tlm {

void ElectricIsource::configure(Configurator& c) {
    c.description("Current source, Q-type: I = iin, U = c + Zc iin");
    c.powerPort("Pel1", _p1);
    c.input("iin", "Current", "A", 10.0, _i);
}

void ElectricIsource::initialize() {}

void ElectricIsource::step(double) {
    const double i = _i();
    _p1.I() = i;
    _p1.U() = _p1.c() + i * _p1.Zc();
}

} // namespace koppla::tlm
