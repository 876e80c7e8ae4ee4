#include "tlm/components/hydraulic/HydraulicVolumeMultiPort.hpp"

#include <cmath>

namespace koppla::tlm {

void HydraulicVolumeMultiPort::configure(Configurator& c) {
    c.description("Hydraulic volume with a multiport: all connections meet in one TLM junction");
    c.powerMultiPort("P1", _p1);
    c.constant("P_high", "High pressure (for animation)", "Pa", 2e7, _pHigh);
    c.input("V", "Volume", "m^3", 1e-3, _V);
    c.input("Beta_e", "Bulk modulus", "Pa", 1e9, _betaE);
    c.input("alpha", "Low-pass coefficient to dampen standing delay-line waves", "-", 0.1, _alpha);
    c.startValue("P1", hyd::q, 0.0);
    c.startValue("P1", hyd::p, 1e5);
}

void HydraulicVolumeMultiPort::initialize() {
    const std::size_t n = _p1.size();
    if (n == 0) fail("port P1 is not connected");
    if (_V() <= 0.0) fail("V must be positive, got {}", _V());
    if (_betaE() <= 0.0) fail("Beta_e must be positive, got {}", _betaE());
    if (_alpha() < 0.0 || _alpha() >= 1.0) fail("alpha must be in [0, 1), got {}", _alpha());
    _lastV = _lastBetaE = _lastAlpha = std::nan("");
    const double Zc = impedance(n, _V(), _betaE(), _alpha(), _timestep);
    // Start: p and q of each connection are its start values; c from p = c + Zc*q with the mean.
    double pTot = 0.0;
    for (const auto& node : _p1) {
        pTot += node.p() + Zc * node.q();
        node.Zc() = Zc;
    }
    const double pMean = pTot / double(n);
    for (const auto& node : _p1) node.c() = 2.0 * pMean - node.p() - Zc * node.q();
}

void HydraulicVolumeMultiPort::step(double) {
    const double V = _V(), betaE = _betaE(), alpha = _alpha();
    if (V != _lastV || betaE != _lastBetaE || alpha != _lastAlpha) {
        _Zc = impedance(_p1.size(), V, betaE, alpha, _timestep);
        _lastV = V;
        _lastBetaE = betaE;
        _lastAlpha = alpha;
    }
    const double Zc = _Zc;
    double cTot = 0.0;
    for (const auto& node : _p1) cTot += node.c() + 2.0 * Zc * node.q();
    const double pMean = cTot / double(_p1.size());
    // Each port's new wave depends only on its own c, q and the mean: write it in place.
    for (const auto& node : _p1) {
        const double c0 = 2.0 * pMean - node.c() - 2.0 * Zc * node.q();
        node.c() = alpha * node.c() + (1.0 - alpha) * c0;
        node.Zc() = Zc;
    }
}

} // namespace koppla::tlm
