#include "tlm/components/signal/SignalRamp.hpp"

namespace koppla::tlm {

void SignalRamp::configure(Configurator& c) {
    c.description("Ramp from y_0 to y_0 + y_A between t_start and t_end");
    c.input("y_0", "Base value", "", 0.0, _y0);
    c.input("y_A", "Amplitude", "", 1.0, _yA);
    c.input("t_start", "Start time", "s", 1.0, _tStart);
    c.input("t_end", "Stop time", "s", 2.0, _tEnd);
    c.output("out", "Ramp output", "", _out);
    c.disableStartValue("out", sig::value);
}

// Hopsan writes the base value at the start, whatever t_start is.
void SignalRamp::initialize() { _out.set(_y0()); }

void SignalRamp::step(double time) {
    const double tStart = _tStart(), tEnd = _tEnd();
    if (time < tStart) {
        _out.set(_y0());
    } else if (time < tEnd) { // empty when t_end <= t_start: no division by zero
        _out.set(_y0() + _yA() * (time - tStart) / (tEnd - tStart));
    } else {
        _out.set(_y0() + _yA());
    }
}

} // namespace koppla::tlm
