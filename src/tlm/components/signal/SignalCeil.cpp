#include "tlm/components/signal/SignalCeil.hpp"

#include <cmath>

namespace koppla::tlm {

void SignalCeil::configure(Configurator& c) {
    c.description("out = ceil(in)");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "ceil(in)", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalCeil::step(double) {
    _out.set(std::ceil(_in()));
}

} // namespace koppla::tlm
