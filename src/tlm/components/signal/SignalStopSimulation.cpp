#include "tlm/components/signal/SignalStopSimulation.hpp"

#include "tlm/components/signal/SignalBoolean.hpp"

namespace koppla::tlm {

void SignalStopSimulation::configure(Configurator& c) {
    c.description("Stops the simulation when in > 0.5");
    c.input("in", "Stop simulation if >0.5", "", 0.0, _in);
    c.constant("message", "Message to show when stopping", "", _message);
}

// The reason is composed here, so that the step does not build a string. Hopsan checks nothing
// in its initialisation: a true input stops the run after the first step.
void SignalStopSimulation::initialize() {
    _reason = _message.empty() ? "Caused by component: " + name() : _message;
}

void SignalStopSimulation::step(double time) {
    if (isTrue(_in())) stopSimulation(time, _reason);
}

} // namespace koppla::tlm
