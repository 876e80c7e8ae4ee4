#include "tlm/components/signal/SignalGreaterThan.hpp"

#include "tlm/components/signal/SignalBoolean.hpp"

namespace koppla::tlm {

void SignalGreaterThan::configure(Configurator& c) {
    c.description("Comparison: 1 if in is greater than x_limit, else 0");
    c.input("in", "Input", "", 0.0, _in);
    c.input("x_limit", "Limit value", "", 0.0, _xLimit);
    c.output("out", "in > x_limit", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalGreaterThan::step(double) { _out.set(toSignal(_in() > _xLimit())); }

} // namespace koppla::tlm
