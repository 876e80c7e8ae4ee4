#include "tlm/components/hydraulic/HydraulicQSource.hpp"

namespace koppla::tlm {

void HydraulicQSource::configure(Configurator& c) {
    c.description("Hydraulic Q-type source: p and q of the port from the inputs in_p, in_q");
    c.input("in_p", "Pressure variable input", "Pa", 0.0, _p);
    c.input("in_q", "Flow variable input", "m^3/s", 0.0, _q);
    c.powerPort("P1", _p1);
}

void HydraulicQSource::initialize() {
    step(_startTime);
}

void HydraulicQSource::step(double) {
    _p1.p() = _p();
    _p1.q() = _q();
}

} // namespace koppla::tlm
