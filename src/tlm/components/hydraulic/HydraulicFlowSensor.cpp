#include "tlm/components/hydraulic/HydraulicFlowSensor.hpp"

namespace koppla::tlm {

void HydraulicFlowSensor::configure(Configurator& c) {
    c.description("Flow sensor");
    c.readPort("P1", _p1);
    c.output("out", "Flow", "m^3/s", _out);
}

void HydraulicFlowSensor::step(double) {
    _out.set(_p1.q());
}

} // namespace koppla::tlm
