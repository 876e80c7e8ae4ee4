#include "tlm/components/hydraulic/HydraulicPressureSensor.hpp"

namespace koppla::tlm {

void HydraulicPressureSensor::configure(Configurator& c) {
    c.description("Pressure sensor");
    c.readPort("P1", _p1);
    c.output("out", "Pressure", "Pa", _out);
}

void HydraulicPressureSensor::step(double) { _out.set(_p1.p()); }

} // namespace koppla::tlm
