#include "tlm/components/signal/SignalSquare.hpp"

#include <cmath>

namespace koppla::tlm {

void SignalSquare::configure(Configurator& c) {
    c.description("out = in^2");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "in^2", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalSquare::step(double) {
    _out.set(_in() * _in());
}

} // namespace koppla::tlm
