#include "tlm/components/hydraulic/Hydraulic43ValveNeutralToTank.hpp"

#include "tlm/components/hydraulic/ValveEdges.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace koppla::tlm {

void Hydraulic43ValveNeutralToTank::configure(Configurator& c) {
    c.description("4/3 directional valve, neutral position A and B to tank, Q-type");
    c.powerPort("PP", _pp, "Supply port");
    c.powerPort("PT", _pt, "Tank port");
    c.powerPort("PA", _pa, "Load port A");
    c.powerPort("PB", _pb, "Load port B");
    c.output("xv", "Spool position", "m", _xv, 0.0);
    c.input("in", "Desired spool position", "m", 0.0, _in);
    c.input("C_q", "Flow Coefficient", "-", 0.67, _Cq);
    c.input("rho", "Oil density", "kg/m^3", 870.0, _rho);
    c.input("d", "Spool Diameter", "m", 0.01, _d);
    c.input("x_vmax", "Maximum Spool Displacement", "m", 0.01, _xvMax);
    c.input("p_c", "Fraction of displacement when central position is open", "-", 0.02, _pC);
    c.input("f_pa", "Fraction of spool circumference that is opening P-A", "-", 1.0, _fPA);
    c.input("f_pb", "Fraction of spool circumference that is opening P-B", "-", 1.0, _fPB);
    c.input("f_at", "Fraction of spool circumference that is opening A-T", "-", 1.0, _fAT);
    c.input("f_bt", "Fraction of spool circumference that is opening B-T", "-", 1.0, _fBT);
    c.input("f_c", "Fraction of spool circumference opening at neutral position", "-", 0.1, _fC);
    c.input("x_pa", "Spool Overlap From Port P To A", "m", -1e-6, _xPA);
    c.input("x_pb", "Spool Overlap From Port P To B", "m", -1e-6, _xPB);
    c.input("x_at", "Spool Overlap From Port A To T", "m", -1e-6, _xAT);
    c.input("x_bt", "Spool Overlap From Port B To T", "m", -1e-6, _xBT);
    c.constant("omega_h", "Resonance Frequency", "rad/s", 100.0, _omegaH);
    c.constant("delta_h", "Damping Factor", "-", 10.0, _deltaH);
}

void Hydraulic43ValveNeutralToTank::initialize() {
    if (_omegaH <= 0.0) fail("omega_h must be positive, got {}", _omegaH);
    if (_deltaH < 0.0) fail("delta_h must not be negative, got {}", _deltaH);
    if (_rho() <= 0.0) fail("rho must be positive, got {}", _rho());
    if (_xvMax() < 0.0) fail("x_vmax must not be negative, got {}", _xvMax());
    _spool.initialize(_timestep, _omegaH, _deltaH, _xv.get(), -_xvMax(), _xvMax());
}

void Hydraulic43ValveNeutralToTank::step(double) {
    const double xvMax = _xvMax();
    const double xv = _spool.update(_in(), -xvMax, xvMax);
    const double k = _Cq() * std::numbers::pi * _d() * _flowRoot(_rho());
    // The neutral opening, added to A-T and B-T: x_vmax at the centre, closed once
    // |xv| >= p_c x_vmax.
    const double kc = k * _fC() * std::max(xvMax - std::fabs(xv) / _pC(), 0.0);
    enum { P, T, A, B };
    solveValveEdges(std::array{_pp, _pt, _pa, _pb},
                    std::array{ValveEdge{P, A, k * std::max(xv - _xPA(), 0.0) * _fPA()},
                               ValveEdge{P, B, k * std::max(-xv - _xPB(), 0.0) * _fPB()},
                               ValveEdge{A, T, k * std::max(-xv - _xAT(), 0.0) * _fAT() + kc},
                               ValveEdge{B, T, k * std::max(xv - _xBT(), 0.0) * _fBT() + kc}});
    _xv.set(xv);
}

} // namespace koppla::tlm
