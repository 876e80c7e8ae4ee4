#include "tlm/components/signal/SignalCosh.hpp"

#include <cmath>

namespace koppla::tlm {

void SignalCosh::configure(Configurator& c) {
    c.description("out = cosh(in)");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "cosh(in)", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalCosh::step(double) {
    _out.set(std::cosh(_in()));
}

} // namespace koppla::tlm
