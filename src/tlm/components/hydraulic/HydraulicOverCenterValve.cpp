#include "tlm/components/hydraulic/HydraulicOverCenterValve.hpp"

#include <cmath>

namespace koppla::tlm {

void HydraulicOverCenterValve::configure(Configurator& c) {
    c.description("Over-centre valve with first-order dynamics, flow forces and hysteresis, "
                  "Q-type");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.powerPort("P_CONTROL", _control, "Control (pilot) pressure (no flow)");
    c.input("p_ref", "Reference Opening Pressure", "Pa", 2e6, _pRef);
    c.input("p_h", "Hysteresis Width", "Pa", 5e5, _pH);
    c.input("a_ratio", "Area ratio", "-", 5.0, _aRatio);
    c.output("xv", "Equivalent spool position", "", _xv, 0.0);
    c.constant("tao", "Time Constant of Spool", "s", 0.01, _tao);
    c.constant("k_cs", "Steady State Characteristic due to Spring", "(m^3/s)/Pa", 1e-8, _kcs);
    c.constant("k_cf", "Steady State Characteristic due to Flow Forces", "(m^3/s)/Pa", 1e-8, _kcf);
    c.constant("q_nom", "Flow with Fully Open Valve and pressure drop p_nom", "m^3/s", 0.001,
               _qNom);
    c.constant("p_nom", "Nominal pressure drop", "Pa", 7e6, _pNom);
}

void HydraulicOverCenterValve::initialize() {
    if (_kcs <= 0.0) fail("k_cs must be positive, got {}", _kcs);
    if (_kcf <= 0.0) fail("k_cf must be positive, got {}", _kcf);
    if (_pNom <= 0.0) fail("p_nom must be positive, got {}", _pNom);
    if (_qNom < 0.0) fail("q_nom must not be negative, got {}", _qNom);
    if (_tao <= 0.0) fail("tao must be positive, got {}", _tao);
    const double sqrtPnom = std::sqrt(_pNom);
    _Cs = sqrtPnom / _kcs;
    _Cf = 1.0 / (_kcf * sqrtPnom);
    _x0Prev = 0.0;
    _spool.initialize(_timestep, 1.0 / _tao, 0.0, _qNom / sqrtPnom);
}

void HydraulicOverCenterValve::step(double) {
    // The force balance uses the pressures of the previous step (the control port's too).
    const double p1 = _p1.p();
    const double b1 = _Cs + _Cf * (p1 - _p2.p());
    const double xs = (p1 - _pRef() + _aRatio() * _control.p()) / b1;
    const double xsh = valveHysteresis(xs, _pH() / b1, _x0Prev);
    const double x0 = _spool.update(xsh);
    solveRestriction(_p1, _p2, [x0](double a, double b, double Za, double Zb) {
        return turbulentFlow(x0, a, b, Za, Zb);
    });
    holdPilotPressure(_control);
    _x0Prev = x0;
    _xv.set(x0);
}

} // namespace koppla::tlm
