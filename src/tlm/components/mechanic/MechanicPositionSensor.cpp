#include "tlm/components/mechanic/MechanicPositionSensor.hpp"

namespace koppla::tlm {

void MechanicPositionSensor::configure(Configurator& c) {
    c.description("Position sensor");
    c.readPort("P1", _p1);
    c.output("out", "Position", "m", _out);
}

void MechanicPositionSensor::step(double) {
    _out.set(_p1.x());
}

} // namespace koppla::tlm
