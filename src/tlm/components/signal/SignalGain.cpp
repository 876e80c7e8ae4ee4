#include "tlm/components/signal/SignalGain.hpp"

namespace koppla::tlm {

void SignalGain::configure(Configurator& c) {
    c.description("Gain: out = k in");
    c.input("in", "Input", "", 0.0, _in);
    c.input("k", "Gain factor", "", 1.0, _k);
    c.output("out", "k in", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalGain::step(double) { _out.set(_k() * _in()); }

} // namespace koppla::tlm
