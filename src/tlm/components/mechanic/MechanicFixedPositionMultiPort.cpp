#include "tlm/components/mechanic/MechanicFixedPositionMultiPort.hpp"

namespace koppla::tlm {

void MechanicFixedPositionMultiPort::configure(Configurator& c) {
    c.description("Fixed position with a multiport: zero velocity, each force equals its wave");
    c.powerMultiPort("Pm1", _pm1);
    c.constant("m_e", "Equivalent Mass", "kg", 1.0, _me);
}

void MechanicFixedPositionMultiPort::initialize() {
    for (const auto& n : _pm1) {
        n.v() = 0.0;
        n.me() = _me;
    }
}

void MechanicFixedPositionMultiPort::step(double) {
    for (const auto& n : _pm1) n.f() = n.c();
}

} // namespace koppla::tlm
