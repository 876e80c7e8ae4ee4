#include "tlm/components/signal/SignalSin.hpp"

#include <cmath>

namespace koppla::tlm {

void SignalSin::configure(Configurator& c) {
    c.description("out = sin(in)");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "sin(in)", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalSin::step(double) {
    _out.set(std::sin(_in()));
}

} // namespace koppla::tlm
