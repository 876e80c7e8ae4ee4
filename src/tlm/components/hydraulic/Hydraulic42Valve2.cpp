#include "tlm/components/hydraulic/Hydraulic42Valve2.hpp"

#include "tlm/components/hydraulic/ValveEdges.hpp"

#include <numbers>

namespace koppla::tlm {

void Hydraulic42Valve2::configure(Configurator& c) {
    c.description("Continuous 4/2 valve without closed position, Q-type");
    c.powerPort("PP", _pp, "Supply port");
    c.powerPort("PT", _pt, "Tank port");
    c.powerPort("PA", _pa, "Load port A");
    c.powerPort("PB", _pb, "Load port B");
    c.output("xv", "Spool position", "m", _xv, 0.0);
    c.input("in", "Desired spool position", "m", 0.0, _in);
    c.input("C_q", "Flow Coefficient", "-", 0.67, _Cq);
    c.input("rho", "Oil density", "kg/m^3", 870.0, _rho);
    c.input("d", "Spool Diameter", "m", 0.01, _d);
    c.input("f_pa", "Fraction of spool circumference that is opening P-A", "-", 1.0, _fPA);
    c.input("f_pb", "Fraction of spool circumference that is opening P-B", "-", 1.0, _fPB);
    c.input("f_at", "Fraction of spool circumference that is opening A-T", "-", 1.0, _fAT);
    c.input("f_bt", "Fraction of spool circumference that is opening B-T", "-", 1.0, _fBT);
    c.input("x_vmax", "Maximum Spool Displacement", "m", 0.01, _xvMax);
    c.constant("omega_h", "Resonance frequency", "rad/s", 100.0, _omegaH);
    c.constant("delta_h", "Damping factor", "-", 1.0, _deltaH);
}

void Hydraulic42Valve2::initialize() {
    if (_omegaH <= 0.0) fail("omega_h must be positive, got {}", _omegaH);
    if (_deltaH < 0.0) fail("delta_h must not be negative, got {}", _deltaH);
    if (_rho() <= 0.0) fail("rho must be positive, got {}", _rho());
    if (_xvMax() < 0.0) fail("x_vmax must not be negative, got {}", _xvMax());
    // Hopsan's filter range is [-x_vmax, x_vmax] although the demand is held in [0, x_vmax]: a
    // negative start value of xv passes through negative openings until the spool is back.
    _spool.initialize(_timestep, _omegaH, _deltaH, _xv.get(), -_xvMax(), _xvMax());
}

void Hydraulic42Valve2::step(double) {
    const double xvMax = _xvMax();
    const double xv = _spool.update(_in(), 0.0, xvMax);
    const double rest = xvMax - xv;
    const double k = _Cq() * std::numbers::pi * _d() * _flowRoot(_rho());
    enum { P, T, A, B };
    solveValveEdges(std::array{_pp, _pt, _pa, _pb},
                    std::array{ValveEdge{P, A, k * xv * _fPA()}, ValveEdge{P, B, k * rest * _fPB()},
                               ValveEdge{A, T, k * rest * _fAT()},
                               ValveEdge{B, T, k * xv * _fBT()}});
    _xv.set(xv);
}

} // namespace koppla::tlm
