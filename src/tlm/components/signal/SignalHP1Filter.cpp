#include "tlm/components/signal/SignalHP1Filter.hpp"

namespace koppla::tlm {

void SignalHP1Filter::configure(Configurator& c) {
    c.description("First-order high-pass filter (s/omega) / (1 + s/omega) with output limits");
    c.input("in", "Input", "", 0.0, _in);
    c.output("out", "Filtered input", "", _out, 0.0);
    c.constant("omega", "Break frequency", "rad/s", 1000.0, _omega);
    c.constant("y_min", "Lower output limit", "", -kHuge, _yMin);
    c.constant("y_max", "Upper output limit", "", kHuge, _yMax);
}

void SignalHP1Filter::initialize() {
    if (!(_omega > 0.0)) fail("omega must be positive, got {}", _omega);
    if (_yMin > _yMax) fail("y_min ({}) is above y_max ({})", _yMin, _yMax);
    const double num[2] = {0.0, 1.0 / _omega};
    const double den[2] = {1.0, 1.0 / _omega};
    // out keeps its start value until the first step; it seeds the filter state.
    _filter.initialize(_timestep, num, den, _in(), _out.get(), _yMin, _yMax);
}

void SignalHP1Filter::step(double) { _out.set(_filter.update(_in())); }

} // namespace koppla::tlm
