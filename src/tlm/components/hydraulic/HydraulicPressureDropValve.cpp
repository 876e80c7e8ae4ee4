#include "tlm/components/hydraulic/HydraulicPressureDropValve.hpp"

#include <cmath>

namespace koppla::tlm {

void HydraulicPressureDropValve::configure(Configurator& c) {
    c.description(
        "Pressure drop valve with first-order dynamics, flow forces and hysteresis, Q-type");
    c.powerPort("P1", _p1, "Inlet");
    c.powerPort("P2", _p2, "Outlet");
    c.input("p_ref", "Reference Opening Pressure", "Pa", 2e6, _pRef);
    c.input("p_h", "Hysteresis Width", "Pa", 5e5, _pH);
    c.output("xv", "Equivalent spool position", "", _xv, 0.0);
    c.constant("tao", "Time Constant of Spool", "s", 0.01, _tao);
    c.constant("k_cs", "Steady State Characteristic due to Spring", "(m^3/s)/Pa", 1e-8, _kcs);
    c.constant("k_cf", "Steady State Characteristic due to Flow Forces", "(m^3/s)/Pa", 1e-8, _kcf);
    c.constant("q_nom", "Flow with Fully Open Valve and pressure drop Pnom", "m^3/s", 0.001, _qNom);
}

void HydraulicPressureDropValve::initialize() {
    if (_kcs <= 0.0) fail("k_cs must be positive, got {}", _kcs);
    if (_kcf <= 0.0) fail("k_cf must be positive, got {}", _kcf);
    if (_qNom < 0.0) fail("q_nom must not be negative, got {}", _qNom);
    if (_tao <= 0.0) fail("tao must be positive, got {}", _tao);
    const double sqrtPnom = std::sqrt(kPnom);
    _Cs = sqrtPnom / _kcs;
    _Cf = 1.0 / (_kcf * sqrtPnom);
    _x0Prev = 0.0;
    _spool.initialize(_timestep, 1.0 / _tao, 0.0, _qNom / sqrtPnom);
}

void HydraulicPressureDropValve::step(double) {
    // Stiffness from the pressures of the previous step; the demanded opening with the waves.
    const double c1 = _p1.c(), c2 = _p2.c(), Zs = _p1.Zc() + _p2.Zc();
    const double pRef = _pRef(), x0Prev = _x0Prev;
    const auto [b1, gamma, b2] = openingStiffness(_Cs, _Cf, _p1.p() - _p2.p(), Zs, x0Prev);
    const double xs = (gamma * (c1 - c2) + b2 * x0Prev / 2.0 - pRef) / (b1 + b2);
    const double xsh = valveHysteresis(xs, _pH() / (b1 + b2), x0Prev);
    // The lag's cut-off rises with the line stiffness b2.
    _spool.setCutoff((1.0 + b2 / b1) / _tao);
    const double x0 = _spool.update(xsh);
    // Cavitation: the flow solved again with the same opening (Hopsan recomputes a demand there
    // that it does not use).
    solveRestriction(_p1, _p2, [x0](double a, double b, double Za, double Zb) {
        return turbulentFlow(x0, a, b, Za, Zb);
    });
    _x0Prev = x0;
    _xv.set(x0);
}

} // namespace koppla::tlm
