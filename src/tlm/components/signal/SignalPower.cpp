#include "tlm/components/signal/SignalPower.hpp"

#include <cmath>

namespace koppla::tlm {

void SignalPower::configure(Configurator& c) {
    c.description("out = |in|^x");
    c.input("in", "", "", 0.0, _in);
    c.input("x", "Exponential", "", 0.0, _x);
    c.output("out", "in^x", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalPower::step(double) {
    _out.set(std::pow(std::abs(_in()), _x()));
}

} // namespace koppla::tlm
