#include "tlm/components/hydraulic/HydraulicPowerSensor.hpp"

namespace koppla::tlm {

void HydraulicPowerSensor::configure(Configurator& c) {
    c.description("Hydraulic power sensor: out = p q");
    c.readPort("P1", _p1);
    c.output("out", "Power", "W", _out);
}

void HydraulicPowerSensor::initialize() {
    step(_startTime);
}

void HydraulicPowerSensor::step(double) {
    _out.set(_p1.p() * _p1.q());
}

} // namespace koppla::tlm
