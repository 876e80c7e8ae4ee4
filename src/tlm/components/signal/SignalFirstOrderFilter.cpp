#include "tlm/components/signal/SignalFirstOrderFilter.hpp"

namespace koppla::tlm {

void SignalFirstOrderFilter::configure(Configurator& c) {
    c.description("First-order filter k (1 + s/omega_num) / (1 + s/omega_den) with output limits");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "Filtered value", "", _out, 0.0);
    c.constant("k", "Gain", "", 1.0, _k);
    c.constant("omega_num", "Numerator break frequency", "rad/s", 1e10, _omegaNum);
    c.constant("omega_den", "Denominator break frequency", "rad/s", 1000.0, _omegaDen);
    c.constant("y_min", "Lower output limit", "", -kHuge, _yMin);
    c.constant("y_max", "Upper output limit", "", kHuge, _yMax);
}

void SignalFirstOrderFilter::initialize() {
    if (!(_omegaNum > 0.0)) fail("omega_num must be positive, got {}", _omegaNum);
    if (!(_omegaDen > 0.0)) fail("omega_den must be positive, got {}", _omegaDen);
    if (_yMin > _yMax) fail("y_min ({}) is above y_max ({})", _yMin, _yMax);
    const double num[2] = {_k, _k / _omegaNum};
    const double den[2] = {1.0, 1.0 / _omegaDen};
    // out keeps its start value until the first step; it seeds the filter state.
    _filter.initialize(_timestep, num, den, _in(), _out.get(), _yMin, _yMax);
}

void SignalFirstOrderFilter::step(double) {
    _out.set(_filter.update(_in()));
}

} // namespace koppla::tlm
