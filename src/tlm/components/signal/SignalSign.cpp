#include "tlm/components/signal/SignalSign.hpp"

namespace koppla::tlm {

void SignalSign::configure(Configurator& c) {
    c.description("out = sign(in), sign(0) = 1");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "sign(in)", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalSign::step(double) {
    _out.set(_in() >= 0.0 ? 1.0 : -1.0);
}

} // namespace koppla::tlm
