#include "tlm/components/signal/SignalSquareWave.hpp"

#include <cmath>
#include <numbers>

namespace koppla::tlm {

void SignalSquareWave::configure(Configurator& c) {
    c.description("Square wave around y_0 with amplitude y_A and frequency f, from t_start on");
    c.input("y_0", "Base value", "", 0.0, _y0);
    c.input("y_A", "Amplitude", "", 1.0, _yA);
    c.input("f", "Frequency", "Hz", 1.0, _f);
    c.input("t_start", "Start time", "s", 0.0, _tStart);
    c.output("out", "Square wave output", "", _out);
    c.disableStartValue("out", sig::value);
}

// Hopsan writes the base value at the start, even when the wave starts at t = 0.
void SignalSquareWave::initialize() { _out.set(_y0()); }

void SignalSquareWave::step(double time) {
    const double tStart = _tStart();
    if (time < tStart) {
        _out.set(_y0());
        return;
    }
    // The sign of the sine decides, as in Hopsan (so rounding at the edges matches too).
    const bool high = std::sin(2.0 * std::numbers::pi * _f() * (time - tStart)) >= 0.0;
    _out.set(high ? _y0() + _yA() : _y0() - _yA());
}

} // namespace koppla::tlm
