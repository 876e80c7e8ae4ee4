#include "tlm/components/signal/SignalSink.hpp"

namespace koppla::tlm {

void SignalSink::configure(Configurator& c) {
    c.description("Sink (scope): shows signals, computes nothing");
    c.readMultiPort("in", _in);
    c.readMultiPort("in_right", _inRight);
    c.input("in_bottom", "Bottom input", "", 0.0, _inBottom);
}

void SignalSink::step(double) {}

} // namespace koppla::tlm
