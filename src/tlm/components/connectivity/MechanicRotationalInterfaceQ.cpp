#include "tlm/components/connectivity/MechanicRotationalInterfaceQ.hpp"

namespace koppla::tlm {

void MechanicRotationalInterfaceQ::configure(Configurator& c) {
    configurePort(
        c, "Rotational interface (Q type): the outside supplies w, a, Je and reads T, c, Zc");
}

void MechanicRotationalInterfaceQ::initialize() {
    writeInputs(_p1.d);
}

// As Hopsan: the torque follows from the node's TLM boundary, T = c + Zc w, with the supplied w.
void MechanicRotationalInterfaceQ::step(double) {
    writeInputs(_p1.d);
    _p1.T() = _p1.c() + _p1.Zc() * _p1.w();
}

} // namespace koppla::tlm
