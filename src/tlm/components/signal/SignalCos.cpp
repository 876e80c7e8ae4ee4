#include "tlm/components/signal/SignalCos.hpp"

#include <cmath>

namespace koppla::tlm {

void SignalCos::configure(Configurator& c) {
    c.description("out = cos(in)");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "cos(in)", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalCos::step(double) {
    _out.set(std::cos(_in()));
}

} // namespace koppla::tlm
