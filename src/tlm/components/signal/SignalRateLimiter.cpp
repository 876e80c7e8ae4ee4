#include "tlm/components/signal/SignalRateLimiter.hpp"

#include <cmath>

namespace koppla::tlm {

void SignalRateLimiter::configure(Configurator& c) {
    c.description("Rate limiter: out follows in with slopes limited to c_up and c_down");
    c.input("c_up", "Maximum increase rate", "unit/s", 1.0, _cUp);
    c.input("c_down", "Maximum decrease rate (negative)", "unit/s", -1.0, _cDown);
    c.input("in", "Input", "", 0.0, _in);
    c.output("out", "Rate-limited input", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalRateLimiter::initialize() { _out.set(_in()); }

void SignalRateLimiter::step(double) {
    const double y = _out.get(), u = _in();
    const double diff = u - y;
    const double rate = diff >= 0.0 ? _cUp() : _cDown();
    // Hopsan compares magnitudes and then moves by the signed rate, so the sign of c_down (and
    // c_up) is used as given.
    if (std::fabs(diff) / _timestep > std::fabs(rate)) _out.set(y + rate * _timestep);
    else _out.set(u);
}

} // namespace koppla::tlm
