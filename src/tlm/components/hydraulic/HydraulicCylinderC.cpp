#include "tlm/components/hydraulic/HydraulicCylinderC.hpp"

#include <algorithm>
#include <limits>

namespace koppla::tlm {

void HydraulicCylinderC::configure(Configurator& c) {
    c.description("Hydraulic cylinder of C-type: variable volumes, friction, leakage, end stops");
    c.constant("use_sl", "Use end stops (stroke limitation)", "", true, _useEndStops);
    c.powerMultiPort("P1", _p1);
    c.powerMultiPort("P2", _p2);
    c.powerPort("P3", _p3);
    c.input("A_1", "Piston area 1", "m^2", 0.001, _A1);
    c.input("A_2", "Piston area 2", "m^2", 0.001, _A2);
    c.input("s_l", "Stroke", "m", 1.0, _sl);
    c.input("V_1", "Dead volume in chamber 1", "m^3", 0.0003, _V1);
    c.input("V_2", "Dead volume in chamber 2", "m^3", 0.0003, _V2);
    c.input("B_p", "Viscous friction", "Ns/m", 1000.0, _Bp);
    c.input("Beta_e", "Bulk modulus", "Pa", 1e9, _betaE);
    c.input("c_leak", "Leakage coefficient", "(m^3/s)/Pa", 1e-11, _cLeak);
    c.output("q_leak", "Internal Leakage Flow", "m^3/s", _qLeak);
}

// Zc = (N + 2)/2 * betaE/V * dt/(1 - alpha): N external connections plus the piston and leakage
// ports meet in the chamber junction.
double HydraulicCylinderC::chamberImpedance(std::size_t n, double betaE, double V, double dt) {
    return double(n + 2) / 2.0 * betaE / V * dt / (1.0 - kAlpha);
}

void HydraulicCylinderC::initialize() {
    _vMinKey.fill(std::numeric_limits<double>::quiet_NaN()); // V_min also depends on the step
    if (_p1.empty()) fail("port P1 is not connected");
    if (_p2.empty()) fail("port P2 is not connected");
    const double A1 = _A1(), A2 = _A2(), sl = _sl(), betaE = _betaE(), cLeak = _cLeak();
    if (A1 < 0.0 || A2 < 0.0)
        fail("piston areas must not be negative, got A_1 = {}, A_2 = {}", A1, A2);
    if (betaE <= 0.0) fail("Beta_e must be positive, got {}", betaE);
    if (_V1() < 0.0 || _V2() < 0.0)
        fail("dead volumes must not be negative, got V_1 = {}, V_2 = {}", _V1(), _V2());
    if (A1 == 0.0 && _V1() == 0.0) fail("chamber 1 has no volume (A_1 = V_1 = 0)");
    if (A2 == 0.0 && _V2() == 0.0) fail("chamber 2 has no volume (A_2 = V_2 = 0)");
    const double dt = _timestep;

    // Every connection of a chamber starts from the port's start values, the flow shared
    // equally (as Hopsan does for multiports).
    const auto& s1 = spec().findPort("P1")->startValues;
    const auto& s2 = spec().findPort("P2")->startValues;
    const double p1 = s1[hyd::p], p2 = s2[hyd::p];
    for (const auto& node : _p1) {
        node.p() = p1;
        node.q() = s1[hyd::q] / double(_p1.size());
    }
    for (const auto& node : _p2) {
        node.p() = p2;
        node.q() = s2[hyd::q] / double(_p2.size());
    }
    const double x3 = _p3.x(), v3 = _p3.v();

    // Volumes from the start position; the minimum uses me = 1 kg (the mass has not written it).
    const double V1min = betaE * dt * dt * A1 * A1 / kWfak;
    const double V2min = betaE * dt * dt * A2 * A2 / kWfak;
    const double V1 = std::max(_V1() - A1 * x3, V1min);
    const double V2 = std::max(_V2() + A2 * (sl + x3), V2min);
    const double Zc1 = chamberImpedance(_p1.size(), betaE, V1, dt);
    const double Zc2 = chamberImpedance(_p2.size(), betaE, V2, dt);

    const double qLeak = cLeak * (p1 - p2);
    _ch1 = {&_p1, p1 + Zc1 * (v3 * A1), p1 - Zc1 * qLeak, Zc1, false};
    _ch2 = {&_p2, p2 + Zc2 * (-v3 * A2), p2 + Zc2 * qLeak, Zc2, false};
    _cxLim = 0.0;

    for (const auto& node : _p1) {
        node.c() = p1 + Zc1 * node.q();
        node.Zc() = Zc1;
    }
    for (const auto& node : _p2) {
        node.c() = p2 + Zc2 * node.q();
        node.Zc() = Zc2;
    }
    _p3.c() = A1 * _ch1.ci - A2 * _ch2.ci;
    _p3.Zc() = A1 * A1 * Zc1 + A2 * A2 * Zc2 + _Bp();
}

// The chamber as a multiport volume (HydraulicVolumeMultiPort) with the two internal ports:
// p_mean = (sum of c_k + 2 Zc q_k) / (N + 2),
// c_k <- alpha c_k + (1 - alpha)(2 p_mean - c_k - 2 Zc q_k).
void HydraulicCylinderC::stepChamber(Chamber& ch, double V, double qi, double ql, double betaE,
                                     double dt) {
    HydraulicMultiNode& ports = *ch.ports;
    const double Zc = chamberImpedance(ports.size(), betaE, V, dt);
    double sum = (ch.ci + Zc * 2.0 * qi) + (ch.cl + Zc * 2.0 * ql);
    bool cavitating = false;
    for (const auto& node : ports) {
        sum += node.c() + 2.0 * Zc * node.q();
        cavitating = cavitating || node.p() == 0.0; // a Q component clamped it last step
    }
    const double pMean = sum / double(ports.size() + 2);
    auto filtered = [&](double c, double q) {
        return kAlpha * c + (1.0 - kAlpha) * (pMean * 2.0 - c - 2.0 * Zc * q);
    };
    ch.ci = filtered(ch.ci, qi);
    ch.cl = filtered(ch.cl, ql);
    for (const auto& node : ports) {
        node.c() = filtered(node.c(), node.q());
        node.Zc() = Zc;
    }
    ch.Zc = Zc;
    ch.cavitating = cavitating;
}

void HydraulicCylinderC::step(double time) {
    const double x3 = _p3.x(), v3 = _p3.v();
    double me = _p3.me();
    const double A1 = _A1(), A2 = _A2(), sl = _sl(), Bp = _Bp(), betaE = _betaE();
    const double cLeak = _cLeak(), dt = _timestep;

    if (me <= 0.0) {
        // The first step may come before the mass has written me (C steps before Q).
        if (time - _startTime > 1.5 * dt)
            fail("the equivalent mass me at P3 must be positive, got {} (at t = {} s)", me, time);
        me = 1.0;
    }

    // Laminar leakage between the two leakage ports, with the previous impedances.
    const double qLeak = cLeak * (_ch1.cl - _ch2.cl) / (1.0 + cLeak * (_ch1.Zc + _ch2.Zc));
    // Piston inflows and volumes, bounded below for stability: V_min = betaE dt^2 A^2 / (wfak me).
    const double qi1 = v3 * A1, qi2 = -v3 * A2;
    if (betaE != _vMinKey[0] || A1 != _vMinKey[1] || A2 != _vMinKey[2] || me != _vMinKey[3]) {
        _V1min = betaE * dt * dt * A1 * A1 / (kWfak * me);
        _V2min = betaE * dt * dt * A2 * A2 / (kWfak * me);
        _vMinKey = {betaE, A1, A2, me};
    }
    const double V1min = _V1min, V2min = _V2min;
    const double V1 = std::max(_V1() - A1 * x3, V1min);
    const double V2 = std::max(_V2() + A2 * (sl + x3), V2min);
    stepChamber(_ch1, V1, qi1, -qLeak, betaE, dt);
    stepChamber(_ch2, V2, qi2, qLeak, betaE, dt);

    double cxLim = 0.0, ZxLim = 0.0;
    if (_useEndStops) endStop(x3, v3, me, sl, cxLim, ZxLim);
    else _cxLim = 0.0;

    // A cavitating chamber pushes with c >= 0 and no impedance (its pressure is a step old).
    const double ci1 = _ch1.cavitating ? std::max(_ch1.ci, 0.0) : _ch1.ci;
    const double ci2 = _ch2.cavitating ? std::max(_ch2.ci, 0.0) : _ch2.ci;
    const double Zc1 = _ch1.cavitating ? 0.0 : _ch1.Zc;
    const double Zc2 = _ch2.cavitating ? 0.0 : _ch2.Zc;
    _p3.c() = A1 * ci1 - A2 * ci2 + cxLim;
    _p3.Zc() = A1 * A1 * Zc1 + A2 * A2 * Zc2 + Bp + ZxLim;
    _qLeak.set(qLeak);
}

// Outside [-s_l, 0] a stiff spring-damper pushes the piston back: Z0 = wfak me/dt,
// ZxLim = Z0/(1 - a), F = Z0 (overshoot)/dt, and the force wave is low-pass filtered with a = 0.5.
void HydraulicCylinderC::endStop(double x3, double v3, double me, double sl, double& cxLim,
                                 double& ZxLim) {
    constexpr double a = 0.5;
    const bool outside = -x3 > sl || -x3 < 0.0;
    double cNew = 0.0;
    ZxLim = 0.0;
    if (outside) {
        const double Z0 = kWfak * me / _timestep;
        const double overshoot = -x3 > sl ? x3 + sl : x3;
        ZxLim = Z0 / (1.0 - a);
        cNew = Z0 * overshoot / _timestep + ZxLim * v3;
    }
    if (!outside || !kEndStopFilterMemory) _cxLim = 0.0; // inside the stroke it forgets
    _cxLim = a * _cxLim + (1.0 - a) * cNew;
    cxLim = _cxLim;
}

} // namespace koppla::tlm
