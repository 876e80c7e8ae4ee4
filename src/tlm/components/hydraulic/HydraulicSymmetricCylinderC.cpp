#include "tlm/components/hydraulic/HydraulicSymmetricCylinderC.hpp"

namespace koppla::tlm {

void HydraulicSymmetricCylinderC::configure(Configurator& c) {
    c.description("Symmetric hydraulic cylinder of C-type (one piston area), end stops");
    c.constant("use_sl", "Use end stops (stroke limitation)", "", true, _useEndStops);
    c.powerMultiPort("P1", _p1);
    c.powerMultiPort("P2", _p2);
    c.powerPort("P3", _p3);
    c.input("s_l", "Stroke", "m", 1.0, _sl);
    c.input("V_1", "Dead volume in chamber 1", "m^3", 0.0003, _V1);
    c.input("V_2", "Dead volume in chamber 2", "m^3", 0.0003, _V2);
    c.input("B_p", "Viscous friction", "Ns/m", 1000.0, _Bp);
    c.input("Beta_e", "Bulk modulus", "Pa", 1e9, _betaE);
    c.input("c_leak", "Leakage coefficient", "(m^3/s)/Pa", 1e-11, _cLeak);
    c.output("q_leak", "Internal Leakage Flow", "m^3/s", _qLeak);
    c.input("A", "Piston Area", "m^2", 0.001, _A);
}

PistonGeometry HydraulicSymmetricCylinderC::geometry() const {
    return {_A(), _A(), _sl(), _V1(), _V2(), _Bp(), _betaE(), _cLeak()};
}

void HydraulicSymmetricCylinderC::initialize() {
    if (_p1.empty()) fail("port P1 is not connected");
    if (_p2.empty()) fail("port P2 is not connected");
    const PistonGeometry g = geometry();
    if (g.A1 < 0.0) fail("the piston area must not be negative, got A = {}", g.A1);
    if (g.betaE <= 0.0) fail("Beta_e must be positive, got {}", g.betaE);
    if (g.V1 < 0.0 || g.V2 < 0.0)
        fail("dead volumes must not be negative, got V_1 = {}, V_2 = {}", g.V1, g.V2);
    if (g.A1 == 0.0 && (g.V1 == 0.0 || g.V2 == 0.0)) fail("a chamber has no volume (A = 0)");
    const auto [c3, Zx3] =
        _chambers.initialize(spec().findPort("P1")->startValues, spec().findPort("P2")->startValues,
                             _p3.x(), _p3.v(), g, _timestep);
    _p3.c() = c3;
    _p3.Zc() = Zx3;
}

void HydraulicSymmetricCylinderC::step(double time) {
    double me = _p3.me();
    if (me <= 0.0) {
        // The first step may come before the mass has written me (C steps before Q).
        if (time - _startTime > 1.5 * _timestep)
            fail("the equivalent mass me at P3 must be positive, got {} (at t = {} s)", me, time);
        me = 1.0;
    }
    const auto r = _chambers.step(_p3.x(), _p3.v(), me, _useEndStops, kEndStopFilterMemory,
                                  geometry(), _timestep);
    _p3.c() = r.c3;
    _p3.Zc() = r.Zx3;
    _qLeak.set(r.qLeak);
}

} // namespace koppla::tlm
