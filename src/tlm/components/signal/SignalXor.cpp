#include "tlm/components/signal/SignalXor.hpp"

#include "tlm/components/signal/SignalBoolean.hpp"

namespace koppla::tlm {

void SignalXor::configure(Configurator& c) {
    c.description("Exclusive or: 1 if exactly one input is true (> 0.5), else 0");
    c.input("in1", "", "", 0.0, _in1);
    c.input("in2", "", "", 0.0, _in2);
    c.output("out", "", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalXor::step(double) {
    _out.set(toSignal(isTrue(_in1()) != isTrue(_in2())));
}

} // namespace koppla::tlm
