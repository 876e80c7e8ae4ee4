#include "tlm/components/mechanic/MechanicForceSensor.hpp"

namespace koppla::tlm {

void MechanicForceSensor::configure(Configurator& c) {
    c.description("Force sensor");
    c.readPort("P1", _p1);
    c.output("out", "Force", "N", _out);
}

void MechanicForceSensor::step(double) {
    _out.set(_p1.f());
}

} // namespace koppla::tlm
