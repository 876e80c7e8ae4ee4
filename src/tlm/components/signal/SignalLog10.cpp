#include "tlm/components/signal/SignalLog10.hpp"

#include <cmath>

namespace koppla::tlm {

void SignalLog10::configure(Configurator& c) {
    c.description("out = log10(in); error = 1 outside its domain");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "log10(in)", "", _out);
    c.disableStartValue("out", sig::value);
    c.output("error", "error", "", _error);
    c.disableStartValue("error", sig::value);
}

void SignalLog10::step(double) {
    const double x = _in();
    const bool outside = x <= 0.0;
    _out.set(outside ? 0.0 : std::log10(x));
    _error.set(outside ? 1.0 : 0.0);
}

} // namespace koppla::tlm
