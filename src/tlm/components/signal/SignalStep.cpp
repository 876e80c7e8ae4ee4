#include "tlm/components/signal/SignalStep.hpp"

namespace koppla::tlm {

void SignalStep::configure(Configurator& c) {
    c.description("Step: y_0 before t_step, y_0 + y_A from then on");
    c.output("out", "Step output", "", _out);
    c.input("y_0", "Base value", "", 0.0, _y0);
    c.input("y_A", "Amplitude", "", 1.0, _yA);
    c.input("t_step", "Step time", "s", 1.0, _tStep);
}

void SignalStep::initialize() { step(_startTime); }

void SignalStep::step(double time) {
    _out.set(time < _tStep() ? _y0() : _y0() + _yA());
}

} // namespace koppla::tlm
