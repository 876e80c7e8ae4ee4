#include "tlm/components/signal/SignalSecondOrderFilter.hpp"

namespace koppla::tlm {

void SignalSecondOrderFilter::configure(Configurator& c) {
    c.description(
        "Second-order filter k (s^2/w1^2 + 2 d1 s/w1 + 1) / (s^2/w2^2 + 2 d2 s/w2 + 1), limited");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "", "", _out, 0.0);
    c.constant("k", "Gain", "-", 1.0, _k);
    c.constant("omega_1", "Numerator break frequency", "rad/s", 1e10, _omega1);
    c.constant("delta_1", "Numerator damp coefficient", "", 1.0, _delta1);
    c.constant("omega_2", "Denominator break frequency", "rad/s", 1000.0, _omega2);
    c.constant("delta_2", "Denominator damp coefficient", "", 1.0, _delta2);
    c.constant("y_min", "Lower output limit", "", -kHuge, _yMin);
    c.constant("y_max", "Upper output limit", "", kHuge, _yMax);
}

void SignalSecondOrderFilter::initialize() {
    if (!(_omega1 > 0.0)) fail("omega_1 must be positive, got {}", _omega1);
    if (!(_omega2 > 0.0)) fail("omega_2 must be positive, got {}", _omega2);
    if (_yMin > _yMax) fail("y_min ({}) is above y_max ({})", _yMin, _yMax);
    const double num[3] = {_k, _k * 2.0 * _delta1 / _omega1, _k / (_omega1 * _omega1)};
    const double den[3] = {1.0, 2.0 * _delta2 / _omega2, 1.0 / (_omega2 * _omega2)};
    // out keeps its start value until the first step; it seeds the filter state.
    _filter.initialize(_timestep, num, den, _in(), _out.get(), _yMin, _yMax);
}

void SignalSecondOrderFilter::step(double) {
    _out.set(_filter.update(_in()));
}

} // namespace koppla::tlm
