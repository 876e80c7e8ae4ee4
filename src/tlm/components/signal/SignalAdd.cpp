#include "tlm/components/signal/SignalAdd.hpp"

namespace koppla::tlm {

void SignalAdd::configure(Configurator& c) {
    c.description("Addition: out = in1 + in2");
    c.input("in1", "First term", "", 0.0, _in1);
    c.input("in2", "Second term", "", 0.0, _in2);
    c.output("out", "in1 + in2", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalAdd::step(double) { _out.set(_in1() + _in2()); }

} // namespace koppla::tlm
