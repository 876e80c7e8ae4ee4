#include "tlm/components/signal/SignalSqrt.hpp"

#include <cmath>

namespace koppla::tlm {

void SignalSqrt::configure(Configurator& c) {
    c.description("out = sqrt(in); error = 1 outside its domain");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "sqrt(in)", "", _out);
    c.disableStartValue("out", sig::value);
    c.output("error", "error", "", _error);
    c.disableStartValue("error", sig::value);
}

void SignalSqrt::step(double) {
    const double x = _in();
    const bool outside = x < 0.0;
    _out.set(outside ? 0.0 : std::sqrt(x));
    _error.set(outside ? 1.0 : 0.0);
}

} // namespace koppla::tlm
