#include "tlm/components/electric/ElectricNodeSensor.hpp"

namespace koppla::tlm {

void ElectricNodeSensor::configure(Configurator& c) {
    c.description("Electric node sensor: voltage, current, wave variable and impedance");
    c.readPort("P1", _p1);
    c.output("u", "Voltage", "V", _u);
    c.output("i", "Current", "A", _i);
    c.output("c", "WaveVariable", "V", _c);
    c.output("Zc", "Charateristc Impedance", "", _Zc); // no unit in Hopsan (it is V/A)
}

void ElectricNodeSensor::initialize() {
    step(_startTime);
}

void ElectricNodeSensor::step(double) {
    _u.set(_p1.U());
    _i.set(_p1.I());
    _c.set(_p1.c());
    _Zc.set(_p1.Zc());
}

} // namespace koppla::tlm
