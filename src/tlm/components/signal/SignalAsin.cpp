#include "tlm/components/signal/SignalAsin.hpp"

#include <algorithm>
#include <cmath>

namespace koppla::tlm {

void SignalAsin::configure(Configurator& c) {
    c.description("out = asin(in); error = 1 outside its domain");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "asin(in)", "", _out);
    c.disableStartValue("out", sig::value);
    c.output("error", "error", "", _error);
    c.disableStartValue("error", sig::value);
}

// Outside [-1, 1] Hopsan gives asin of the nearer end and raises the error flag.
void SignalAsin::step(double) {
    const double x = _in();
    const bool outside = x > 1.0 || x < -1.0;
    _out.set(std::asin(std::clamp(x, -1.0, 1.0)));
    _error.set(outside ? 1.0 : 0.0);
}

} // namespace koppla::tlm
