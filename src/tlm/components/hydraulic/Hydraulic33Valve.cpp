#include "tlm/components/hydraulic/Hydraulic33Valve.hpp"

#include "tlm/numerics/Hydraulics.hpp"

#include <cmath>
#include <numbers>

namespace koppla::tlm {

namespace {

// The (c, Zc) pair a port offers the valve; cavitation replaces it by (0, 0).
struct Wave {
    double c, Zc;
};

} // namespace

void Hydraulic33Valve::configure(Configurator& c) {
    c.description("3/3 directional valve (closed centre), Q-type");
    c.powerPort("PP", _pp, "Supply port");
    c.powerPort("PT", _pt, "Tank port");
    c.powerPort("PA", _pa, "Load port A");
    c.output("xv", "Spool position", "m", _xv);
    c.input("in", "Desired spool position", "m", 0.0, _in);
    c.input("C_q", "Flow Coefficient", "-", 0.67, _Cq);
    c.input("rho", "Oil density", "kg/m^3", 870.0, _rho);
    c.input("d", "Spool Diameter", "m", 0.01, _d);
    c.input("f_pa", "Fraction of spool circumference that is opening P-A", "-", 1.0, _fPA);
    c.input("f_at", "Fraction of spool circumference that is opening A-T", "-", 1.0, _fAT);
    c.input("x_vmax", "Maximum Spool Displacement", "m", 0.01, _xvMax);
    c.input("x_pa", "Spool Overlap From Port P To A", "m", -1e-6, _xPA);
    c.input("x_at", "Spool Overlap From Port A To T", "m", -1e-6, _xAT);
    c.constant("omega_h", "Resonance Frequency", "rad/s", 100.0, _omegaH);
    c.constant("delta_h", "Damping Factor", "-", 1.0, _deltaH);
}

void Hydraulic33Valve::initialize() {
    if (_omegaH <= 0.0) fail("omega_h must be positive, got {}", _omegaH);
    if (_deltaH < 0.0) fail("delta_h must not be negative, got {}", _deltaH);
    if (_rho() <= 0.0) fail("rho must be positive, got {}", _rho());
    if (_xvMax() < 0.0) fail("x_vmax must not be negative, got {}", _xvMax());
    _spool.initialize(_timestep, _omegaH, _deltaH, _xv.get(), -_xvMax(), _xvMax());
}

void Hydraulic33Valve::step(double) {
    const double xvMax = _xvMax();
    const double xv = _spool.update(_in(), -xvMax, xvMax);

    // Openings past each overlap; Ks = Cq f pi d x sqrt(2/rho).
    const double Cq = _Cq(), d = _d(), root = _flowRoot(_rho());
    constexpr double pi = std::numbers::pi;
    const double kPA = Cq * _fPA() * pi * d * std::max(xv - _xPA(), 0.0) * root;
    const double kAT = Cq * _fAT() * pi * d * std::max(-xv - _xAT(), 0.0) * root;

    Wave P{_pp.c(), _pp.Zc()}, T{_pt.c(), _pt.Zc()}, A{_pa.c(), _pa.Zc()};
    double qPA = turbulentFlow(kPA, P.c, A.c, P.Zc, A.Zc);
    double qAT = turbulentFlow(kAT, A.c, T.c, A.Zc, T.Zc);
    double qp = -qPA, qt = qAT, qa = qPA - qAT;

    // Cavitation: a port whose pressure would be negative is held at p = 0 (c = Zc = 0); the
    // edges are solved again and, as in Hopsan, only the edge on the spool's side carries flow.
    bool cavitation = false;
    auto check = [&](Wave& w, double flow) {
        if (w.c + flow * w.Zc < 0.0) {
            w = {0.0, 0.0};
            cavitation = true;
        }
    };
    check(A, qa);
    check(P, qp);
    check(T, qt);
    if (cavitation) {
        qPA = turbulentFlow(kPA, P.c, A.c, P.Zc, A.Zc);
        qAT = turbulentFlow(kAT, A.c, T.c, A.Zc, T.Zc);
        if (xv >= 0.0) {
            qp = -qPA;
            qa = qPA;
            qt = 0.0;
        } else {
            qp = 0.0;
            qa = -qAT;
            qt = qAT;
        }
    }

    _pp.p() = P.c + qp * P.Zc;
    _pp.q() = qp;
    _pt.p() = T.c + qt * T.Zc;
    _pt.q() = qt;
    _pa.p() = A.c + qa * A.Zc;
    _pa.q() = qa;
    _xv.set(xv);
}

} // namespace koppla::tlm
