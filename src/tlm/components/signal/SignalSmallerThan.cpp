#include "tlm/components/signal/SignalSmallerThan.hpp"

#include "tlm/components/signal/SignalBoolean.hpp"

namespace koppla::tlm {

void SignalSmallerThan::configure(Configurator& c) {
    c.description("Comparison: 1 if in is smaller than x_limit, else 0");
    c.input("in", "Input", "", 0.0, _in);
    c.input("x_limit", "Limit value", "", 0.0, _xLimit);
    c.output("out", "in < x_limit", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalSmallerThan::step(double) { _out.set(toSignal(_in() < _xLimit())); }

} // namespace koppla::tlm
