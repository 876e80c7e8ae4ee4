#include "tlm/components/signal/SignalHP2Filter.hpp"

namespace koppla::tlm {

void SignalHP2Filter::configure(Configurator& c) {
    c.description(
        "Second-order high-pass filter (s^2/omega^2) / (s^2/omega^2 + 2 delta s/omega + 1)");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "", "", _out, 0.0);
    c.constant("omega", "Break frequency", "rad/s", 1000.0, _omega);
    c.constant("delta", "Damp coefficient", "", 1.0, _delta);
    c.constant("y_min", "Lower output limit", "", -kHuge, _yMin);
    c.constant("y_max", "Upper output limit", "", kHuge, _yMax);
}

void SignalHP2Filter::initialize() {
    if (!(_omega > 0.0)) fail("omega must be positive, got {}", _omega);
    if (_yMin > _yMax) fail("y_min ({}) is above y_max ({})", _yMin, _yMax);
    const double w2 = _omega * _omega;
    const double num[3] = {0.0, 0.0, 1.0 / w2};
    const double den[3] = {1.0, 2.0 * _delta / _omega, 1.0 / w2};
    // out keeps its start value until the first step; it seeds the filter state.
    _filter.initialize(_timestep, num, den, _in(), _out.get(), _yMin, _yMax);
}

void SignalHP2Filter::step(double) {
    _out.set(_filter.update(_in()));
}

} // namespace koppla::tlm
