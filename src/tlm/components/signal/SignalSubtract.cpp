#include "tlm/components/signal/SignalSubtract.hpp"

namespace koppla::tlm {

void SignalSubtract::configure(Configurator& c) {
    c.description("Subtraction: out = in1 - in2");
    c.input("in1", "Minuend", "", 0.0, _in1);
    c.input("in2", "Subtrahend", "", 0.0, _in2);
    c.output("out", "in1 - in2", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalSubtract::step(double) { _out.set(_in1() - _in2()); }

} // namespace koppla::tlm
