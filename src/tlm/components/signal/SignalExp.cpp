#include "tlm/components/signal/SignalExp.hpp"

#include <cmath>

namespace koppla::tlm {

void SignalExp::configure(Configurator& c) {
    c.description("out = exp(in)");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "exp(in)", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalExp::step(double) {
    _out.set(std::exp(_in()));
}

} // namespace koppla::tlm
