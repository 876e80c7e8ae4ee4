#include "tlm/components/signal/SignalDivide.hpp"

namespace koppla::tlm {

void SignalDivide::configure(Configurator& c) {
    c.description("Division: out = in1 / in2; a zero divisor stops the simulation");
    c.input("in1", "Dividend", "", 0.0, _in1);
    c.input("in2", "Divisor", "", 0.0, _in2);
    c.output("out", "in1 / in2", "", _out);
    c.disableStartValue("out", sig::value);
}

// At the start a zero divisor is tolerated (start values are often zero): out = 0.
void SignalDivide::initialize() {
    const double divisor = _in2();
    _out.set(divisor == 0.0 ? 0.0 : _in1() / divisor);
}

void SignalDivide::step(double time) {
    const double divisor = _in2();
    if (divisor == 0.0) fail("division by zero at t = {} s", time);
    _out.set(_in1() / divisor);
}

} // namespace koppla::tlm
