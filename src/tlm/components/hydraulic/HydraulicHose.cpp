#include "tlm/components/hydraulic/HydraulicHose.hpp"

#include <cmath>
#include <numbers>

namespace koppla::tlm {

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kKappa = 1.25; // filter constant of the friction model
constexpr double kCriticalReynolds = 2300.0;
} // namespace

void HydraulicHose::configure(Configurator& c) {
    c.description("Hose: transmission line with laminar/turbulent friction and wall damping");
    c.powerPort("P1", _e1.node);
    c.powerPort("P2", _e2.node);
    c.input("rho", "Oil density", "kg/m^3", 870.0, _rho);
    c.input("eta", "Dynamic oil viscosity", "Pa s", 0.03, _eta);
    c.input("d", "Line diameter", "m", 0.03, _d);
    c.input("l", "Line length", "m", 1.0, _l);
    c.constant("beta_e", "Bulk modulus", "Pa", 1e9, _betaE);
    c.constant("eta_w", "Equivalent wall viscosity", "Pa s", 0.03, _etaW);
}

double HydraulicHose::frictionDrop(double q, double d, double l, double rho, double eta,
                                   double& R) {
    const double re = std::fabs(4.0 * rho * q / (kPi * d * eta));
    if (re < kCriticalReynolds) {
        R = 128.0 * eta * l / (kPi * d * d * d * d); // Hagen-Poiseuille
        return R * q;
    }
    // Blasius: Fanning factor F = 0.079 Re^-1/4, dp = 32 rho F l q|q| / (pi^2 d^5); R is the
    // slope d(dp)/dq = 1.75 dp/q.
    // (Written in Hopsan's order of operations, so that the results agree to the last bit.)
    const double F = 0.079 * std::pow(re, -0.25);
    R = 1.75 * 32.0 * rho * F * l * std::fabs(q) / (kPi * kPi * d * d * d * d * d);
    return 32.0 * rho * F * l * std::fabs(q) * q / (kPi * kPi * d * d * d * d * d);
}

void HydraulicHose::initialize() {
    const double rho = _rho(), eta = _eta(), d = _d(), l = _l(), dt = _timestep;
    if (!(rho > 0.0)) fail("rho must be positive, got {}", rho);
    if (!(eta > 0.0)) fail("eta must be positive, got {}", eta);
    if (!(d > 0.0)) fail("d must be positive, got {}", d);
    if (!(l > 0.0)) fail("l must be positive, got {}", l);
    if (!(_betaE > 0.0)) fail("beta_e must be positive, got {}", _betaE);
    if (!(_etaW > 0.0)) fail("eta_w must be positive, got {}", _etaW);

    const double Rtot = 128.0 * eta * l / (kPi * d * d * d * d);
    _Rw = 128.0 * _etaW * l / (kPi * d * d * d * d);
    const double a = std::sqrt(_betaE / rho); // speed of sound
    const double TL = l / a;                  // wave travel time
    // As Hopsan: NT keeps its +0.5 (it is not rounded) in the filter constants and in the
    // impedance, whose area is corrected for the difference between NT dt and TL.
    double NT = TL / dt + 0.5;
    const auto slots = static_cast<std::size_t>(NT + 1.0);
    _TN = NT * dt;
    const double area = kPi * d * d / 4.0;
    _Zc0 = rho * a / (area * TL / _TN);
    if (NT < 1.0) NT = 1.0;
    _TN = NT * dt;
    const double den = 2.0 * kKappa * NT + 1.0;
    _BC = 1.0 / den;
    _AC = -(2.0 * kKappa * NT - 1.0) / den;
    _delaySteps = static_cast<std::size_t>(NT);
    _write = 0;

    for (End* e : {&_e1, &_e2}) {
        const double p = e->node.p(), q = e->node.q();
        const double wave = p + _Zc0 * q;
        e->sent.assign(slots, wave);
        e->Rprev = Rtot;
        e->R = Rtot;
        e->laminarState = Rtot * q * (1.0 - _BC);
        e->turbulentState = 0.0;
        const double one[2] = {1.0, 0.0}; // the coefficients are set every step
        e->friction.initialize(dt, one, one, wave, wave);
        e->wall.initialize(dt, one, one, wave, wave);
        e->node.c() = p - (_Zc0 + _BC * Rtot) * q;
        e->node.Zc() = _Zc0 + _BC * Rtot;
    }
}

void HydraulicHose::step(double) {
    const double rho = _rho(), eta = _eta(), d = _d(), l = _l();
    const std::size_t slots = _e1.sent.size();
    _write = _write + 1 == slots ? 0 : _write + 1;
    // The wave sent NT - 1 steps ago arrives now (the C->Q exchange adds the last step).
    const std::size_t read = (_write + slots + 1 - _delaySteps) % slots;

    double drop[2], flow[2], wave[2];
    End* ends[2] = {&_e1, &_e2};
    for (int i = 0; i < 2; ++i) {
        End& e = *ends[i];
        flow[i] = e.node.q();
        double Rnow = 0.0;
        drop[i] = frictionDrop(flow[i], d, l, rho, eta, Rnow);
        e.R = 0.5 * (Rnow + e.Rprev); // averaged with the previous step against chatter
        e.Rprev = e.R;
    }
    const double RL = 0.5 * (_e1.R + _e2.R);
    const double W1 = 1.0 / (kKappa * _TN);
    const double W2 = W1 * std::exp(RL / (2.0 * _Zc0));
    const double W3 = _Rw / (2.0 * _Zc0 * _TN);
    const double W4 = W3 * std::exp(_Rw / (2.0 * _Zc0));
    const double numF[2] = {1.0, 1.0 / W2}, denF[2] = {1.0, 1.0 / W1};
    const double numW[2] = {1.0, 1.0 / W4}, denW[2] = {1.0, 1.0 / W3};
    for (int i = 0; i < 2; ++i) {
        End& e = *ends[i];
        e.sent[_write] = e.node.c() + 2.0 * _Zc0 * flow[i];
        e.friction.setNumDen(numF, denF);
        e.wall.setNumDen(numW, denW);
        wave[i] = e.wall.update(e.friction.update(e.sent[read]));
    }
    for (int i = 0; i < 2; ++i) {
        End& e = *ends[i];
        const double Rq = e.R * flow[i];
        e.laminarState = -_AC * (e.laminarState + _BC * e.R * flow[i]) + _BC * e.R * flow[i];
        e.turbulentState = -_AC * e.turbulentState + 2.0 * _BC * (drop[i] - Rq);
        // The wave from the other end plus the filtered friction terms.
        e.node.c() = wave[1 - i] + e.laminarState - _BC * Rq + e.turbulentState;
        e.node.Zc() = _Zc0 + _BC * e.R;
    }
}

} // namespace koppla::tlm
