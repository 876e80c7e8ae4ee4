#include "tlm/components/mechanic/MechanicSpeedSensor.hpp"

namespace koppla::tlm {

void MechanicSpeedSensor::configure(Configurator& c) {
    c.description("Velocity sensor");
    c.readPort("P1", _p1);
    c.output("out", "Velocity", "m/s", _out);
}

void MechanicSpeedSensor::step(double) {
    _out.set(_p1.v());
}

} // namespace koppla::tlm
