#include "tlm/components/signal/SignalTimestep.hpp"

namespace koppla::tlm {

void SignalTimestep::configure(Configurator& c) {
    c.description("The simulation time step of the system the component is in");
    c.output("ts", "System simulation time step length", "s", _ts);
    c.disableStartValue("ts", sig::value);
}

} // namespace koppla::tlm
