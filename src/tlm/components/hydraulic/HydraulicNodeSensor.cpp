#include "tlm/components/hydraulic/HydraulicNodeSensor.hpp"

namespace koppla::tlm {

void HydraulicNodeSensor::configure(Configurator& c) {
    c.description("Hydraulic node sensor: pressure, flow, wave variable and impedance");
    c.readPort("P1", _p1);
    c.output("p", "Pressure", "Pa", _p);
    c.output("q", "Flow", "m^3/s", _q);
    c.output("c", "WaveVariable", "Pa", _c);
    c.output("Zc", "Charateristc Impedance", "", _Zc); // no unit in Hopsan (it is Pa s/m^3)
}

void HydraulicNodeSensor::initialize() {
    step(_startTime);
}

void HydraulicNodeSensor::step(double) {
    _p.set(_p1.p());
    _q.set(_p1.q());
    _c.set(_p1.c());
    _Zc.set(_p1.Zc());
}

} // namespace koppla::tlm
