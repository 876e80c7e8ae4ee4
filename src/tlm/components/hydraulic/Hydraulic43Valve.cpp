#include "tlm/components/hydraulic/Hydraulic43Valve.hpp"

#include "tlm/numerics/Hydraulics.hpp"

#include <cmath>
#include <numbers>

namespace koppla::tlm {

namespace {

// The (c, Zc) pair a port offers the valve; cavitation replaces it by (0, 0).
struct Wave {
    double c, Zc;
};

struct Flows {
    double p, t, a, b; // flow out of each port into the valve's neighbour (Hopsan's q_i)
};

// Each metering edge solved on its own with the turbulent TLM formula; the port flows are the
// sums of the edges that meet there.
Flows solveEdges(const double K[4], const Wave& P, const Wave& T, const Wave& A, const Wave& B) {
    const double qPA = turbulentFlow(K[0], P.c, A.c, P.Zc, A.Zc);
    const double qPB = turbulentFlow(K[1], P.c, B.c, P.Zc, B.Zc);
    const double qAT = turbulentFlow(K[2], A.c, T.c, A.Zc, T.Zc);
    const double qBT = turbulentFlow(K[3], B.c, T.c, B.Zc, T.Zc);
    return {-qPA - qPB, qAT + qBT, qPA - qAT, qPB - qBT};
}

} // namespace

void Hydraulic43Valve::configure(Configurator& c) {
    c.description("4/3 directional valve (closed centre), Q-type");
    c.powerPort("PP", _pp, "Supply port");
    c.powerPort("PT", _pt, "Tank port");
    c.powerPort("PA", _pa, "Load port A");
    c.powerPort("PB", _pb, "Load port B");
    c.output("xv", "Spool position", "m", _xv);
    c.input("in", "Desired spool position", "m", 0.0, _in);
    c.input("C_q", "Flow Coefficient", "-", 0.67, _Cq);
    c.input("rho", "Oil density", "kg/m^3", 870.0, _rho);
    c.input("d", "Spool Diameter", "m", 0.01, _d);
    c.input("f_pa", "Fraction of spool circumference that is opening P-A", "-", 1.0, _fPA);
    c.input("f_pb", "Fraction of spool circumference that is opening P-B", "-", 1.0, _fPB);
    c.input("f_at", "Fraction of spool circumference that is opening A-T", "-", 1.0, _fAT);
    c.input("f_bt", "Fraction of spool circumference that is opening B-T", "-", 1.0, _fBT);
    c.input("x_pa", "Spool Overlap From Port P To A", "m", -1e-6, _xPA);
    c.input("x_pb", "Spool Overlap From Port P To B", "m", -1e-6, _xPB);
    c.input("x_at", "Spool Overlap From Port A To T", "m", -1e-6, _xAT);
    c.input("x_bt", "Spool Overlap From Port B To T", "m", -1e-6, _xBT);
    c.input("x_vmax", "Maximum Spool Displacement", "m", 0.01, _xvMax);
    c.constant("omega_h", "Resonance frequency", "rad/s", 100.0, _omegaH);
    c.constant("delta_h", "Damping factor", "-", 1.0, _deltaH);
}

void Hydraulic43Valve::initialize() {
    if (_omegaH <= 0.0) fail("omega_h must be positive, got {}", _omegaH);
    if (_deltaH < 0.0) fail("delta_h must not be negative, got {}", _deltaH);
    if (_rho() <= 0.0) fail("rho must be positive, got {}", _rho());
    if (_xvMax() < 0.0) fail("x_vmax must not be negative, got {}", _xvMax());
    _spool.initialize(_timestep, _omegaH, _deltaH, _xv.get(), -_xvMax(), _xvMax());
}

void Hydraulic43Valve::step(double) {
    const double xvMax = _xvMax();
    const double xv = _spool.update(_in(), -xvMax, xvMax);

    // Openings past each overlap; Ks = Cq f pi d x sqrt(2/rho).
    const double Cq = _Cq(), d = _d(), root = _flowRoot(_rho());
    constexpr double pi = std::numbers::pi;
    const double K[4] = {
        Cq * _fPA() * pi * d * std::max(xv - _xPA(), 0.0) * root,
        Cq * _fPB() * pi * d * std::max(-xv - _xPB(), 0.0) * root,
        Cq * _fAT() * pi * d * std::max(-xv - _xAT(), 0.0) * root,
        Cq * _fBT() * pi * d * std::max(xv - _xBT(), 0.0) * root,
    };

    Wave P{_pp.c(), _pp.Zc()}, T{_pt.c(), _pt.Zc()}, A{_pa.c(), _pa.Zc()}, B{_pb.c(), _pb.Zc()};
    Flows q = solveEdges(K, P, T, A, B);
    // Cavitation: a port whose pressure would be negative is held at p = 0 (c = Zc = 0) and
    // all edges are solved again (the new pressures are not checked again, as in Hopsan).
    bool cavitation = false;
    auto check = [&](Wave& w, double flow) {
        if (w.c + flow * w.Zc < 0.0) {
            w = {0.0, 0.0};
            cavitation = true;
        }
    };
    check(A, q.a);
    check(B, q.b);
    check(P, q.p);
    check(T, q.t);
    if (cavitation) q = solveEdges(K, P, T, A, B);

    _pp.p() = P.c + q.p * P.Zc;
    _pp.q() = q.p;
    _pt.p() = T.c + q.t * T.Zc;
    _pt.q() = q.t;
    _pa.p() = A.c + q.a * A.Zc;
    _pa.q() = q.a;
    _pb.p() = B.c + q.b * B.Zc;
    _pb.q() = q.b;
    _xv.set(xv);
}

} // namespace koppla::tlm
