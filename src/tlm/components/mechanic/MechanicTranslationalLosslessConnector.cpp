#include "tlm/components/mechanic/MechanicTranslationalLosslessConnector.hpp"

namespace koppla::tlm {

void MechanicTranslationalLosslessConnector::configure(Configurator& c) {
    c.description("Lossless massless connector between two translational C components, Q-type");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
}

void MechanicTranslationalLosslessConnector::initialize() {
    _length = _p1.x() + _p2.x();
    // Hopsan starts the integrator from P1's start state (u = -v1, x2 = L - x1 = x2).
    _position.initialize(_timestep, -_p1.v(), _length - _p1.x());
}

void MechanicTranslationalLosslessConnector::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double Zsum = Zc1 + Zc2;
    if (Zsum == 0.0)
        fail("P1 and P2 both have zero characteristic impedance: connect TLM elements (springs) "
             "with Zc > 0 at the ends");
    const double v2 = (c1 - c2) / Zsum;
    const double v1 = -v2;
    const double x2 = _position.update(v2);
    _p1.f() = c1 + Zc1 * v1;
    _p1.x() = _length - x2;
    _p1.v() = v1;
    _p2.f() = c2 + Zc2 * v2;
    _p2.x() = x2;
    _p2.v() = v2;
}

} // namespace koppla::tlm
