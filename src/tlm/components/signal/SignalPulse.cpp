#include "tlm/components/signal/SignalPulse.hpp"

namespace koppla::tlm {

void SignalPulse::configure(Configurator& c) {
    c.description("Pulse: y_0 + y_A between t_start and t_end, y_0 otherwise");
    c.input("y_0", "Base value", "", 0.0, _y0);
    c.input("y_A", "Amplitude", "", 1.0, _yA);
    c.input("t_start", "Start time", "s", 1.0, _tStart);
    c.input("t_end", "Stop time", "s", 2.0, _tEnd);
    c.output("out", "Pulse", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalPulse::initialize() { _out.set(_y0()); }

void SignalPulse::step(double time) {
    // Hopsan tests the middle of the step, so edges that fall on a step time are not at the mercy
    // of the accumulated time's rounding.
    const double t = time + 0.5 * _timestep;
    const bool on = t >= _tStart() && t < _tEnd();
    _out.set(on ? _y0() + _yA() : _y0());
}

} // namespace koppla::tlm
