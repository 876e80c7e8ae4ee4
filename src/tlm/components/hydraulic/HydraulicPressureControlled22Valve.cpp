#include "tlm/components/hydraulic/HydraulicPressureControlled22Valve.hpp"

#include "tlm/components/hydraulic/ValveEdges.hpp"

#include <numbers>

namespace koppla::tlm {

void HydraulicPressureControlled22Valve::configure(Configurator& c) {
    c.description("Pressure controlled 2/2 valve, closed in neutral, Q-type");
    c.powerPort("PP", _pp, "Supply port");
    c.powerPort("PA", _pa, "Port A");
    c.powerPort("PC", _pc, "Pilot pressure (no flow)");
    c.output("x_v", "Spool position", "m", _xv, 0.0);
    c.input("Fs_min", "Minimum pressure for opening the valve", "Pa", 1e5, _FsMin);
    c.input("Fs_max", "Pressure for fully opening the valve", "Pa", 1e6, _FsMax);
    c.input("C_q", "Flow coefficient", "-", 0.67, _Cq);
    c.input("rho", "Oil density", "kg/m^3", 870.0, _rho);
    c.input("d", "Spool diameter", "m", 0.01, _d);
    c.input("f_pa", "Fraction of spool diameter that is opening P-A", "", 1.0, _fPA);
    c.input("f_bt", "Fraction of spool diameter that is opening B-T (not used)", "", 1.0, _fBT);
    c.input("x_vmax", "Maximum spool position", "", 0.01, _xvMax);
    c.constant("omega_h", "Resonance frequency", "rad/s", 100.0, _omegaH);
    c.constant("delta_h", "Damping factor", "-", 1.0, _deltaH);
}

void HydraulicPressureControlled22Valve::initialize() {
    if (_omegaH <= 0.0) fail("omega_h must be positive, got {}", _omegaH);
    if (_deltaH < 0.0) fail("delta_h must not be negative, got {}", _deltaH);
    if (_rho() <= 0.0) fail("rho must be positive, got {}", _rho());
    if (_xvMax() < 0.0) fail("x_vmax must not be negative, got {}", _xvMax());
    _spool.initialize(_timestep, _omegaH, _deltaH, _xvMax());
}

// The pilot's wave variable sets the spool demand; each metering edge is solved on its own
// with Ks = Cq f pi d x sqrt(2/rho).
void HydraulicPressureControlled22Valve::step(double) {
    const double xvMax = _xvMax();
    const double xv = _spool.update(_pc.c(), _FsMin(), _FsMax(), xvMax);
    const double k = _Cq() * std::numbers::pi * _d() * _flowRoot(_rho());
    enum { P, A };
    solveValveEdges(std::array{_pp, _pa}, std::array{ValveEdge{P, A, k * xv * _fPA()}});
    holdPilotPort(_pc);
    _xv.set(xv);
}

} // namespace koppla::tlm
