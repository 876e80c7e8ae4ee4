#include "tlm/components/signal/SignalCounter.hpp"

#include "tlm/components/signal/SignalBoolean.hpp"

namespace koppla::tlm {

void SignalCounter::configure(Configurator& c) {
    c.constant("r", "Count rising flags", "", true, _rising);
    c.constant("f", "Count falling flags", "", true, _falling);
    c.description("Counter of the rising (r) and/or falling (f) flanks of in (in > 0.5 is true)");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "", "", _out);
    c.disableStartValue("out", sig::value);
}

// As Hopsan: the count starts at 0 whatever the start value of out, and the input counts as
// false before the first step (an input that starts true counts as a rising flank).
void SignalCounter::initialize() {
    _out.set(0.0);
    _previous = false;
}

void SignalCounter::step(double) {
    const bool in = isTrue(_in());
    if ((_rising && in && !_previous) || (_falling && !in && _previous)) _out.set(_out.get() + 1.0);
    _previous = in;
}

} // namespace koppla::tlm
