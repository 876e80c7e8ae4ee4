#include "tlm/components/hydraulic/Hydraulic22Valve.hpp"

#include "tlm/numerics/Hydraulics.hpp"

#include <cmath>
#include <numbers>

namespace koppla::tlm {

void Hydraulic22Valve::configure(Configurator& c) {
    c.description("2/2 valve, Q-type");
    c.powerPort("PP", _pp);
    c.powerPort("PA", _pa);
    c.input("in", "Desired spool position", "", 0.0, _in);
    c.output("xv", "Spool position", "", _xv);
    c.input("C_q", "Flow Coefficient", "-", 0.67, _Cq);
    c.input("rho", "Oil density", "kg/m^3", 870.0, _rho);
    c.input("d", "Spool Diameter", "m", 0.01, _d);
    c.input("f", "Spool Fraction of the Diameter", "-", 1.0, _f);
    c.input("x_vmax", "Maximum Spool Displacement", "m", 0.01, _xvMax);
    c.constant("omega_h", "Resonance Frequency", "rad/s", 100.0, _omegaH);
    c.constant("delta_h", "Damping Factor", "-", 1.0, _deltaH);
}

void Hydraulic22Valve::initialize() {
    if (_omegaH <= 0.0) fail("omega_h must be positive, got {}", _omegaH);
    if (_deltaH < 0.0) fail("delta_h must not be negative, got {}", _deltaH);
    if (_rho() <= 0.0) fail("rho must be positive, got {}", _rho());
    if (_xvMax() < 0.0) fail("x_vmax must not be negative, got {}", _xvMax());
    _spool.initialize(_timestep, _omegaH, _deltaH, _xv.get(), 0.0, _xvMax()); // opens one way
    // Hopsan's 2/2 valve already takes one step here (spool and flow): kept for equal results.
    step(_startTime);
}

void Hydraulic22Valve::step(double) {
    const double xv = _spool.update(_in(), 0.0, _xvMax());
    // Ks = Cq f pi d xv sqrt(2/rho): no overlap.
    const double K = _Cq() * _f() * std::numbers::pi * _d() * xv * _flowRoot(_rho());

    double cp = _pp.c(), Zcp = _pp.Zc(), ca = _pa.c(), Zca = _pa.Zc();
    double qa = turbulentFlow(K, cp, ca, Zcp, Zca);
    double qp = -qa;
    // Cavitation: a port whose pressure would be negative is held at p = 0 (c = Zc = 0) and the
    // flow is solved again.
    const bool cavA = ca + qa * Zca < 0.0, cavP = cp + qp * Zcp < 0.0;
    if (cavA) ca = Zca = 0.0;
    if (cavP) cp = Zcp = 0.0;
    if (cavA || cavP) {
        qa = turbulentFlow(K, cp, ca, Zcp, Zca);
        qp = -qa;
    }

    _pp.p() = cp + qp * Zcp;
    _pp.q() = qp;
    _pa.p() = ca + qa * Zca;
    _pa.q() = qa;
    _xv.set(xv);
}

} // namespace koppla::tlm
