#include "tlm/components/hydraulic/Hydraulic22PoppetValve.hpp"

#include <cmath>
#include <numbers>

namespace koppla::tlm {

void Hydraulic22PoppetValve::configure(Configurator& c) {
    c.description("2/2 poppet valve with a damping chamber, Q-type");
    c.powerPort("PN", _pn, "Nose port (small area A_N)");
    c.powerPort("PS", _ps, "Side port (ring area A_C - A_N)");
    c.powerPort("PC", _pc, "Damping chamber port");
    c.output("xv_out", "Spool position", "", _xvOut, 0.0);
    c.input("C_q", "Flow Coefficient", "-", 0.67, _Cq);
    c.input("rho", "Oil density", "kg/m^3", 870.0, _rho);
    c.input("d_1", "Small diameter", "m", 10e-3, _d1);
    c.input("d_2", "Big diameter", "m", 10e-3, _d2);
    c.input("k", "Spring constant", "N/m", 1e4, _k);
    c.input("F_0", "Spring pre-load", "N", 100.0, _F0);
    c.input("f", "Fraction of poppet diameter that is opening", "-", 1.0, _f);
    c.constant("x_vmax", "Maximum Spool Displacement", "m", 0.01, _xvMax);
    c.constant("d_d", "Damp orifice diam.", "m", 0.1e-3, _dd);
}

void Hydraulic22PoppetValve::initialize() {
    if (!(_rho() > 0.0)) fail("rho must be positive, got {}", _rho());
    constexpr double pi = std::numbers::pi;
    _AN = pi * _d1() * _d1() / 4.0;
    _AC = pi * _d2() * _d2() / 4.0;
    _AS = _AC - _AN;
    if (!(_AC > 0.0)) fail("d_2 must be positive, got {}", _d2());
    _K3 = _Cq() * pi * _dd * _dd / 4.0 * std::sqrt(2.0 / _rho());
    _x = {_timestep, 0.0, _xvMax, 0.0, limit(_xvOut.get(), 0.0, _xvMax)};
}

// Main flow S -> N through Cq pi d1 f x sqrt(2/rho); the chamber pressure from the poppet's
// force balance pc = (A_N p_N + A_S p_S - F_0 - k x)/A_C drives the damping orifice flow q_C
// (chamber side impedance 0), and the poppet moves with v = q_C/A_C.
void Hydraulic22PoppetValve::step(double) {
    double cN = _pn.c(), ZcN = _pn.Zc(), cS = _ps.c(), ZcS = _ps.Zc(), cC = _pc.c(), ZcC = _pc.Zc();
    const double x = _x.y1;
    const double K21 = _Cq() * std::numbers::pi * _d1() * _f() * x * std::sqrt(2.0 / _rho());
    const double spring = _F0() + _k() * x;
    double qN = turbulentFlow(K21, cS, cN, ZcN, ZcS);
    double pN = cN + ZcN * qN, pS = cS - ZcS * qN;
    double pch = (_AN * pN + _AS * pS - spring) / _AC;
    const double qC = turbulentFlow(_K3, pch, cC, 0.0, ZcC);
    const double pC = cC + ZcC * qC;
    double v = qC / _AC;
    // Cavitation: the main flow and the poppet's speed are solved again, but the chamber port
    // keeps the first solution's flow and pressure (Hopsan).
    const bool cavitation = pN < 0.0 || pS < 0.0 || pC < 0.0;
    if (pN < 0.0) cN = ZcN = 0.0;
    if (pS < 0.0) cS = ZcS = 0.0;
    if (pC < 0.0) cC = ZcC = 0.0;
    if (cavitation) {
        qN = turbulentFlow(K21, cS, cN, ZcN, ZcS);
        pN = cN + ZcN * qN;
        pS = cS - ZcS * qN;
        pch = (_AN * pN + _AS * pS - spring) / _AC;
        v = turbulentFlow(_K3, pch, cC, 0.0, ZcC) / _AC;
    }
    const double xNew = _x.update(v);
    _pn.p() = pN;
    _pn.q() = qN;
    _ps.p() = pS;
    _ps.q() = -qN;
    _pc.p() = pC;
    _pc.q() = qC;
    _xvOut.set(xNew);
}

} // namespace koppla::tlm
