#include "tlm/components/mechanic/MechanicNodeSensor.hpp"

namespace koppla::tlm {

void MechanicNodeSensor::configure(Configurator& c) {
    c.description("Mechanic node sensor: all node variables as signals");
    c.readPort("P1", _p1, "Sensor port");
    c.output("out_f", "Force", "N", _f);
    c.output("out_v", "Velocity", "m/s", _v);
    c.output("out_x", "Position", "m", _x);
    c.output("out_c", "Wave variable", "N", _c);
    c.output("out_z", "Char. impedance", "", _Zc);
    c.output("out_em", "Equivalent mass", "kg", _me);
}

void MechanicNodeSensor::step(double) {
    _f.set(_p1.f());
    _v.set(_p1.v());
    _x.set(_p1.x());
    _c.set(_p1.c());
    _Zc.set(_p1.Zc());
    _me.set(_p1.me());
}

} // namespace koppla::tlm
