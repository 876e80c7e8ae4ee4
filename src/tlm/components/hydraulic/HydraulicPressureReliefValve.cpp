#include "tlm/components/hydraulic/HydraulicPressureReliefValve.hpp"

#include "tlm/numerics/Hydraulics.hpp"

#include <cmath>

namespace koppla::tlm {

void HydraulicPressureReliefValve::configure(Configurator& c) {
    c.description("Pressure relief valve with first-order dynamics, flow forces and hysteresis");
    c.powerPort("P1", _p1, "High pressure side");
    c.powerPort("P2", _p2, "Low pressure side");
    c.output("xv", "Equivalent spool position", "", _xv);
    c.input("p_max", "Maximum opening pressure", "Pa", 2e7, _pMax);
    c.input("tao", "Time Constant of Spool", "s", 0.01, _tao);
    c.input("p_h", "Hysteresis Width", "Pa", 5e5, _pH);
    c.constant("k_cs", "Steady State Characteristic due to Spring", "(m^3/s)/Pa", 1e-8, _kcs);
    c.constant("k_cf", "Steady State Characteristic due to Flow Forces", "(m^3/s)/Pa", 1e-8, _kcf);
    c.constant("q_nom", "Flow with Fully Open Valve and pressure drop Pnom", "m^3/s", 0.001, _qNom);
}

void HydraulicPressureReliefValve::initialize() {
    if (_kcs <= 0.0) fail("k_cs must be positive, got {}", _kcs);
    if (_kcf <= 0.0) fail("k_cf must be positive, got {}", _kcf);
    if (_qNom < 0.0) fail("q_nom must not be negative, got {}", _qNom);
    if (_tao() <= 0.0) fail("tao must be positive, got {}", _tao());
    if (_pH() < 0.0) fail("p_h must not be negative, got {}", _pH());
    // The valve's flow coefficient x0 (q = x0 sqrt(dp)) is the "spool position"; fully open it
    // passes q_nom at p_nom.
    const double sqrtPnom = std::sqrt(kPnom);
    _x0Max = _qNom / sqrtPnom;
    _Cs = sqrtPnom / _kcs;
    _Cf = 1.0 / (_kcf * sqrtPnom);
    _x0Prev = 0.0;
    const double wCutoff = 1.0 / _tao();
    const double num[2] = {1.0, 0.0};
    const double den[2] = {1.0, 1.0 / wCutoff};
    _spool.initialize(_timestep, num, den, 0.0, 0.0, 0.0, _x0Max);
}

void HydraulicPressureReliefValve::step(double) {
    // The characteristic uses the pressures of the previous step.
    const double p1Old = _p1.p(), p2Old = _p2.p();
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), Zc2 = _p2.Zc();
    const double pMax = _pMax(), pH = _pH(), tao = _tao();
    const double Zs = Zc1 + Zc2;

    // Stiffness of the steady-state characteristic: spring plus flow forces (only when opening).
    const double dpCf = (p1Old - p2Old) * _Cf;
    const double b1 = dpCf < 0.0 ? _Cs : _Cs + dpCf;
    // gamma and b2 account for the pressure drop the flow itself causes through Zc1 + Zc2.
    const double rootDp = 2.0 * std::sqrt(std::fabs(p1Old - p2Old));
    const double gammaDen = rootDp + Zs * _x0Prev;
    const double gamma = gammaDen != 0.0 ? rootDp / gammaDen : 1.0;
    const double b2 = std::max(gamma * Zs * (0.5 * rootDp), 0.0);

    // Demanded opening, hysteresis around the previous one, then the spool filter whose cut-off
    // frequency rises with b2.
    const double xs = (gamma * c1 + b2 * _x0Prev / 2.0 - pMax) / (b1 + b2);
    const double xh = pH / (b1 + b2);
    const double xsh = hysteresis(xs, xh, _x0Prev);
    const double wCutoff = (1.0 + b2 / b1) * 1.0 / tao;
    const double num[2] = {1.0, 0.0};
    const double den[2] = {1.0, 1.0 / wCutoff};
    _spool.setNumDen(num, den);
    const double x0 = _spool.update(xsh);

    // The flow through the opening x0 (its flow coefficient), with the same opening if cavitating.
    solveRestriction(_p1, _p2, [x0](double a, double b, double Za, double Zb) {
        return turbulentFlow(x0, a, b, Za, Zb);
    });
    _x0Prev = x0;
    _xv.set(x0);
}

} // namespace koppla::tlm
