#include "tlm/components/electric/ElectricSwitch.hpp"

namespace koppla::tlm {

void ElectricSwitch::configure(Configurator& c) {
    c.description("Switch, Q-type: state > 0.5 conducts (no resistance), otherwise open");
    c.powerPort("Pel1", _p1);
    c.powerPort("Pel2", _p2);
    c.input("state", "State=1 means conducting", "", 0.1, _state);
}

void ElectricSwitch::initialize() {}

// Closed: U1 = U2, so I2 = (c1 - c2)/(Zc1 + Zc2); open: I2 = 0.
void ElectricSwitch::step(double time) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const bool closed = _state() > 0.5;
    double i2 = 0.0;
    if (closed) {
        // Hopsan divides by Zc1 + Zc2 always (0/0 when open between ideal sources); koppla
        // computes the open switch as zero current and stops on a closed one between two ideal
        // sources, where no current is defined.
        if (Zc1 + Zc2 == 0.0)
            fail("closed between two ports of zero impedance (ideal sources) at t = {} s", time);
        i2 = (c1 - c2) / (Zc1 + Zc2);
    }
    _p1.U() = c1 - i2 * Zc1;
    _p1.I() = -i2;
    _p2.U() = c2 + i2 * Zc2;
    _p2.I() = i2;
}

} // namespace koppla::tlm
