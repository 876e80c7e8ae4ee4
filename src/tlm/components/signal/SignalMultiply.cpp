#include "tlm/components/signal/SignalMultiply.hpp"

namespace koppla::tlm {

void SignalMultiply::configure(Configurator& c) {
    c.description("Multiplication: out = in1 in2");
    c.input("in1", "First factor", "", 1.0, _in1);
    c.input("in2", "Second factor", "", 1.0, _in2);
    c.output("out", "in1 in2", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalMultiply::step(double) { _out.set(_in1() * _in2()); }

} // namespace koppla::tlm
