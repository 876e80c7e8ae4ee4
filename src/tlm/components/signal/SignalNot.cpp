#include "tlm/components/signal/SignalNot.hpp"

#include "tlm/components/signal/SignalBoolean.hpp"

namespace koppla::tlm {

void SignalNot::configure(Configurator& c) {
    c.description("Logical not of a boolean signal (true is > 0.5)");
    c.input("in", "Operand", "", 0.0, _in);
    c.output("out", "not in", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalNot::step(double) { _out.set(toSignal(!isTrue(_in()))); }

} // namespace koppla::tlm
