#include "tlm/components/hydraulic/HydraulicLosslessConnector.hpp"

#include <algorithm>

namespace koppla::tlm {

void HydraulicLosslessConnector::configure(Configurator& c) {
    c.description(
        "Lossless connector, Q-type: one pressure at both ports, q = (c1 - c2)/(Zc1 + Zc2)");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
}

void HydraulicLosslessConnector::initialize() {
    if (_p1.Zc() + _p2.Zc() == 0.0)
        fail("characteristic impedance cannot be zero: lossless connectors must be connected to "
             "at least one capacitive component (for example a volume)");
}

void HydraulicLosslessConnector::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double q = (c1 - c2) / (Zc1 + Zc2);
    // As Hopsan: the pressures are clamped at zero without solving the flow again.
    _p1.p() = std::max(c1 - q * Zc1, 0.0);
    _p1.q() = -q;
    _p2.p() = std::max(c2 + q * Zc2, 0.0);
    _p2.q() = q;
}

} // namespace koppla::tlm
