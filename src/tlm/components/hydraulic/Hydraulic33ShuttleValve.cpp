#include "tlm/components/hydraulic/Hydraulic33ShuttleValve.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace koppla::tlm {

void Hydraulic33ShuttleValve::configure(Configurator& c) {
    c.description("3/3 shuttle valve (closed centre), Q-type");
    c.powerPort("PP", _pp, "Supply port");
    c.powerPort("PT", _pt, "Tank port");
    c.powerPort("PA", _pa, "Load port");
    c.output("xv_out", "Spool position", "", _xvOut, 0.0);
    c.input("C_q", "Flow Coefficient", "-", 0.67, _Cq);
    c.input("rho", "Oil density", "kg/m^3", 870.0, _rho);
    c.input("d", "Spool Diameter", "m", 0.01, _d);
    c.input("f_pa", "Fraction of spool circumference that is opening P-A", "-", 1.0, _fPA);
    c.input("f_at", "Fraction of spool circumference that is opening A-T", "-", 1.0, _fAT);
    c.input("x_pa", "Spool Overlap From Port P To A", "m", -1e-6, _xPA);
    c.input("x_at", "Spool Overlap From Port A To T", "m", -1e-6, _xAT);
    c.constant("x_vmax", "Maximum Spool Displacement", "m", 0.01, _xvMax);
    // Hopsan labels the two diameters "mm" but uses them in metres.
    c.constant("d_1", "Damp orifice 1 diam.", "m", 1.0e-3, _d1);
    c.constant("d_2", "Damp orifice 2 diam.", "m", 1.0e-3, _d2);
}

void Hydraulic33ShuttleValve::initialize() {
    if (!(_rho() > 0.0)) fail("rho must be positive, got {}", _rho());
    if (!(_d() > 0.0)) fail("d must be positive, got {}", _d());
    constexpr double pi = std::numbers::pi;
    const double root = std::sqrt(2.0 / _rho());
    _K1 = _Cq() * pi * _d1 * _d1 / 4.0 * root;
    _K2 = _Cq() * pi * _d2 * _d2 / 4.0 * root;
    _A = pi * _d() * _d() / 4.0;
    if (!(_K1 * _K1 + _K2 * _K2 > 0.0)) fail("d_1 and d_2 must not both be zero");
    // Hopsan seeds the integrator's delayed input with the start position as well.
    _xv = limit(_xvOut.get(), -_xvMax, _xvMax);
    _v1 = _xv;
}

void Hydraulic33ShuttleValve::step(double) {
    // The spool end chamber between the damping orifices K1 (from P) and K2 (to T) takes the
    // pressure that balances their flows; the flow through K1 moves the spool (area A). Uses the
    // pressures of the previous step.
    const double pP = _pp.p(), pT = _pt.p();
    const double K11 = _K1 * _K1, K22 = _K2 * _K2;
    const double pm = (K11 * pP + K22 * pT) / (K11 + K22);
    const double v = sign(pP - pm) * _K1 * std::sqrt(std::fabs(pP - pm)) / _A;
    const double x = _xv + 0.5 * _timestep * (v + _v1);
    if (x > _xvMax || x < -_xvMax) {
        _xv = x > _xvMax ? _xvMax : -_xvMax;
        _v1 = 0.0;
    } else {
        _xv = x;
        _v1 = v;
    }
    const double xv = _xv;

    const double k = _Cq() * std::numbers::pi * _d() * std::sqrt(2.0 / _rho());
    const double Kpa = k * _fPA() * std::max(-xv - _xPA(), 0.0);
    const double Kat = k * _fAT() * std::max(xv - _xAT(), 0.0);
    double cp = _pp.c(), Zcp = _pp.Zc(), ct = _pt.c(), Zct = _pt.Zc(), ca = _pa.c(), Zca = _pa.Zc();
    double qpa = turbulentFlow(Kpa, cp, ca, Zcp, Zca), qat = turbulentFlow(Kat, ca, ct, Zca, Zct);
    // Cavitation: a port with p < 0 gets c = Zc = 0 and both edges are solved once more.
    const bool cavA = ca + (qpa - qat) * Zca < 0.0, cavP = cp - qpa * Zcp < 0.0;
    const bool cavT = ct + qat * Zct < 0.0;
    if (cavA) ca = Zca = 0.0;
    if (cavP) cp = Zcp = 0.0;
    if (cavT) ct = Zct = 0.0;
    if (cavA || cavP || cavT) {
        qpa = turbulentFlow(Kpa, cp, ca, Zcp, Zca);
        qat = turbulentFlow(Kat, ca, ct, Zca, Zct);
    }
    const double qp = -qpa, qa = qpa - qat, qt = qat;
    _pp.p() = cp + qp * Zcp;
    _pp.q() = qp;
    _pa.p() = ca + qa * Zca;
    _pa.q() = qa;
    _pt.p() = ct + qt * Zct;
    _pt.q() = qt;
    _xvOut.set(xv);
}

} // namespace koppla::tlm
