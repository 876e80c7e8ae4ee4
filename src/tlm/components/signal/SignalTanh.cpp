#include "tlm/components/signal/SignalTanh.hpp"

#include <cmath>

namespace koppla::tlm {

void SignalTanh::configure(Configurator& c) {
    c.description("out = tanh(in)");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "tanh(in)", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalTanh::step(double) {
    _out.set(std::tanh(_in()));
}

} // namespace koppla::tlm
