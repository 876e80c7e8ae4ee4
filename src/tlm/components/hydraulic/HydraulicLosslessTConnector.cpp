#include "tlm/components/hydraulic/HydraulicLosslessTConnector.hpp"

#include <algorithm>

namespace koppla::tlm {

void HydraulicLosslessTConnector::configure(Configurator& c) {
    c.description(
        "Lossless T-connector, Q-type: p = (sum c_k/Zc_k)/(sum 1/Zc_k), q_k = (p - c_k)/Zc_k");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.powerPort("P3", _p3);
}

void HydraulicLosslessTConnector::initialize() {
    if (_p1.Zc() == 0.0 || _p2.Zc() == 0.0 || _p3.Zc() == 0.0)
        fail("characteristic impedance cannot be zero: lossless T-connectors must be connected to "
             "a capacitive component (for example a volume)");
}

void HydraulicLosslessTConnector::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double c3 = _p3.c(), Zc3 = _p3.Zc();
    const double p = (c1 / Zc1 + c2 / Zc2 + c3 / Zc3) / (1.0 / Zc1 + 1.0 / Zc2 + 1.0 / Zc3);
    // As Hopsan: the flows use the unclamped pressure, the pressure is then clamped at zero.
    _p1.q() = (p - c1) / Zc1;
    _p2.q() = (p - c2) / Zc2;
    _p3.q() = (p - c3) / Zc3;
    const double pOut = std::max(p, 0.0);
    _p1.p() = pOut;
    _p2.p() = pOut;
    _p3.p() = pOut;
}

} // namespace koppla::tlm
