#include "tlm/components/hydraulic/HydraulicDifferentialPressureSensor.hpp"

namespace koppla::tlm {

void HydraulicDifferentialPressureSensor::configure(Configurator& c) {
    c.description("Differential pressure sensor: out = p1 - p2");
    c.readPort("P1", _p1);
    c.readPort("P2", _p2);
    c.output("out", "Differential Pressure (P1 - P2)", "Pa", _out);
}

void HydraulicDifferentialPressureSensor::initialize() {
    step(_startTime);
}

void HydraulicDifferentialPressureSensor::step(double) {
    _out.set(_p1.p() - _p2.p());
}

} // namespace koppla::tlm
