#include "tlm/components/signal/SignalAcos.hpp"

#include <algorithm>
#include <cmath>

namespace koppla::tlm {

void SignalAcos::configure(Configurator& c) {
    c.description("out = acos(in); error = 1 outside its domain");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "acos(in)", "", _out);
    c.disableStartValue("out", sig::value);
    c.output("error", "error", "", _error);
    c.disableStartValue("error", sig::value);
}

// Outside [-1, 1] Hopsan gives acos of the nearer end and raises the error flag.
void SignalAcos::step(double) {
    const double x = _in();
    const bool outside = x > 1.0 || x < -1.0;
    _out.set(std::acos(std::clamp(x, -1.0, 1.0)));
    _error.set(outside ? 1.0 : 0.0);
}

} // namespace koppla::tlm
