#include "tlm/components/hydraulic/HydraulicSpringLoadedPistonC.hpp"

namespace koppla::tlm {

void HydraulicSpringLoadedPistonC::configure(Configurator& c) {
    c.description("Spring-loaded hydraulic piston of C-type: constant spring force, end stops");
    c.powerMultiPort("P1", _p1);
    c.powerMultiPort("P2", _p2);
    c.powerPort("P3", _p3);
    c.constant("use_sl", "Use end stops (stroke limitation)", "", true, _useEndStops);
    c.input("A_1", "Piston area 1", "m^2", 0.001, _A1);
    c.input("A_2", "Piston area 2", "m^2", 0.001, _A2);
    c.input("s_l", "Stroke", "m", 1.0, _sl);
    c.input("F_s", "Spring force", "N", 1000.0, _Fs);
    c.input("V_1", "Dead volume in chamber 1", "m^3", 0.0003, _V1);
    c.input("V_2", "Dead volume in chamber 2", "m^3", 0.0003, _V2);
    c.input("B_p", "Viscous friction", "Ns/m", 1000.0, _Bp);
    c.input("Beta_e", "Bulk modulus", "Pa", 1e9, _betaE);
    c.input("c_leak", "Leakage coefficient", "(m^3/s)/Pa", 1e-11, _cLeak);
}

PistonGeometry HydraulicSpringLoadedPistonC::geometry() const {
    return {_A1(), _A2(), _sl(), _V1(), _V2(), _Bp(), _betaE(), _cLeak()};
}

void HydraulicSpringLoadedPistonC::initialize() {
    if (_p1.empty()) fail("port P1 is not connected");
    if (_p2.empty()) fail("port P2 is not connected");
    const PistonGeometry g = geometry();
    if (g.A1 < 0.0 || g.A2 < 0.0)
        fail("piston areas must not be negative, got A_1 = {}, A_2 = {}", g.A1, g.A2);
    if (g.betaE <= 0.0) fail("Beta_e must be positive, got {}", g.betaE);
    if (g.V1 < 0.0 || g.V2 < 0.0)
        fail("dead volumes must not be negative, got V_1 = {}, V_2 = {}", g.V1, g.V2);
    if (g.A1 == 0.0 && g.V1 == 0.0) fail("chamber 1 has no volume (A_1 = V_1 = 0)");
    if (g.A2 == 0.0 && g.V2 == 0.0) fail("chamber 2 has no volume (A_2 = V_2 = 0)");
    const auto [c3, Zx3] =
        _chambers.initialize(spec().findPort("P1")->startValues, spec().findPort("P2")->startValues,
                             _p3.x(), _p3.v(), g, _timestep);
    _p3.c() = c3; // as Hopsan: the spring force enters from the first step on
    _p3.Zc() = Zx3;
}

void HydraulicSpringLoadedPistonC::step(double time) {
    double me = _p3.me();
    if (me <= 0.0) {
        if (time - _startTime > 1.5 * _timestep)
            fail("the equivalent mass me at P3 must be positive, got {} (at t = {} s)", me, time);
        me = 1.0;
    }
    const auto r = _chambers.step(_p3.x(), _p3.v(), me, _useEndStops, kEndStopFilterMemory,
                                  geometry(), _timestep);
    _p3.c() = r.c3 - _Fs(); // the spring force against the pressure of chamber 1
    _p3.Zc() = r.Zx3;
}

} // namespace koppla::tlm
