#include "tlm/components/hydraulic/HydraulicVolume.hpp"

namespace koppla::tlm {

void HydraulicVolume::configure(Configurator& c) {
    c.description("Hydraulic volume: continuity dp/dt = Beta_e/V (q1 + q2) as a one-step TLM line");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.input("alpha", "Low pass coefficient to dampen standing delayline waves", "-", 0.1, _alpha);
    c.constant("V", "Volume", "m^3", 1e-3, _V);
    c.constant("Beta_e", "Bulkmodulus", "Pa", 1e9, _betaE);
    c.constant("P_high", "High pressure (for animation)", "Pa", 2e7, _pHigh);
    for (const char* port : {"P1", "P2"}) {
        c.startValue(port, hyd::q, 0.0);
        c.startValue(port, hyd::p, 1e5);
        c.disableStartValue(port, hyd::c);
        c.disableStartValue(port, hyd::Zc);
    }
}

void HydraulicVolume::initialize() {
    const double alpha = _alpha();
    if (!(_V > 0.0)) fail("V must be positive, got {}", _V);
    if (!(_betaE > 0.0)) fail("Beta_e must be positive, got {}", _betaE);
    if (!(alpha >= 0.0 && alpha < 1.0)) fail("alpha must be in [0, 1), got {}", alpha);
    _Zc = impedance(_V, _betaE, alpha, _timestep);
    // The nodes hold this component's start values; each port's wave comes from the other port.
    const double c1 = _p2.p() + _Zc * _p2.q();
    const double c2 = _p1.p() + _Zc * _p1.q();
    _p1.c() = c1;
    _p2.c() = c2;
    _p1.Zc() = _Zc;
    _p2.Zc() = _Zc;
}

void HydraulicVolume::step(double) {
    const double alpha = _alpha();
    const double c1 = _p1.c(), c2 = _p2.c();
    // Waves crossing the volume in one step, then low-pass filtered against standing waves.
    const double c1Star = c2 + 2.0 * _Zc * _p2.q();
    const double c2Star = c1 + 2.0 * _Zc * _p1.q();
    _p1.c() = alpha * c1 + (1.0 - alpha) * c1Star;
    _p2.c() = alpha * c2 + (1.0 - alpha) * c2Star;
    _p1.Zc() = _Zc;
    _p2.Zc() = _Zc;
}

} // namespace koppla::tlm
