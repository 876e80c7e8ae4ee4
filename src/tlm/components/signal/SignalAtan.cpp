#include "tlm/components/signal/SignalAtan.hpp"

#include <cmath>

namespace koppla::tlm {

void SignalAtan::configure(Configurator& c) {
    c.description("out = atan(in)");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "atan(in)", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalAtan::step(double) {
    _out.set(std::atan(_in()));
}

} // namespace koppla::tlm
