#include "tlm/components/signal/SignalSub.hpp"

namespace koppla::tlm {

void SignalSub::configure(Configurator& c) {
    c.description("Sum of the signals on insum minus the sum of the signals on insub");
    c.readMultiPort("insum", _insum, "Added terms (any number of connections)");
    c.readMultiPort("insub", _insub, "Subtracted terms (any number of connections)");
    c.output("out", "sum(insum)-sum(insub)", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalSub::step(double) {
    double sum = 0.0;
    for (const SignalIn& term : _insum) sum += term();
    for (const SignalIn& term : _insub) sum -= term();
    _out.set(sum);
}

} // namespace koppla::tlm
