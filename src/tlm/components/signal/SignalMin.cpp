#include "tlm/components/signal/SignalMin.hpp"

namespace koppla::tlm {

void SignalMin::configure(Configurator& c) {
    c.description("The smallest of all signals connected to the multiport in");
    c.readMultiPort("in", _in, "Inputs (any number of connections)");
    c.output("out", "Min of the inputs", "", _out);
    c.disableStartValue("out", sig::value);
}

// Hopsan reads one dummy input of value 0 when nothing is connected.
void SignalMin::step(double) {
    if (_in.empty()) {
        _out.set(0.0);
        return;
    }
    double value = _in.front()();
    for (const SignalIn& x : _in)
        if (x() < value) value = x();
    _out.set(value);
}

} // namespace koppla::tlm
