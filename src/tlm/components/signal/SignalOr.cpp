#include "tlm/components/signal/SignalOr.hpp"

#include "tlm/components/signal/SignalBoolean.hpp"

namespace koppla::tlm {

void SignalOr::configure(Configurator& c) {
    c.description("Logical or of two boolean signals (true is > 0.5)");
    c.input("in1", "First operand", "", 0.0, _in1);
    c.input("in2", "Second operand", "", 0.0, _in2);
    c.output("out", "in1 or in2", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalOr::step(double) { _out.set(toSignal(isTrue(_in1()) || isTrue(_in2()))); }

} // namespace koppla::tlm
