#include "tlm/components/signal/SignalSum.hpp"

namespace koppla::tlm {

void SignalSum::configure(Configurator& c) {
    c.description("Sum of all signals connected to the multiport in");
    c.readMultiPort("in", _in, "Terms (any number of connections)");
    c.output("out", "Sum of inputs", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalSum::step(double) {
    double sum = 0.0;
    for (const SignalIn& term : _in) sum += term();
    _out.set(sum);
}

} // namespace koppla::tlm
