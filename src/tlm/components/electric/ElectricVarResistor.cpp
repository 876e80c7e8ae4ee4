#include "tlm/components/electric/ElectricVarResistor.hpp"

namespace koppla::tlm {

void ElectricVarResistor::configure(Configurator& c) {
    c.description("Variable resistor, Q-type: I = Conduct (U1 - U2), Conduct read every step");
    c.powerPort("Pel1", _p1);
    c.powerPort("Pel2", _p2);
    c.input("Conduct", "Conductivity (1/resistance)", "A/V", 0.1, _G);
}

void ElectricVarResistor::initialize() {}

// The laminar restriction in TLM form: I2 = G (c1 - c2)/(1 + G (Zc1 + Zc2)).
void ElectricVarResistor::step(double) {
    const double G = _G(), c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double i2 = (c1 - c2) * G / (1.0 + G * (Zc1 + Zc2));
    _p1.U() = c1 - i2 * Zc1;
    _p1.I() = -i2;
    _p2.U() = c2 + i2 * Zc2;
    _p2.I() = i2;
}

} // namespace koppla::tlm
