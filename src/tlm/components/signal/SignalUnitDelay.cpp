#include "tlm/components/signal/SignalUnitDelay.hpp"

namespace koppla::tlm {

void SignalUnitDelay::configure(Configurator& c) {
    c.description("Unit delay: the readers of out see in one time step late; breaks loops");
    c.input("in", "Input", "", 0.0, _in);
    c.output("out", "Input of the previous step", "", _out, 0.0);
}

void SignalUnitDelay::step(double) { _out.set(_in()); }

} // namespace koppla::tlm
