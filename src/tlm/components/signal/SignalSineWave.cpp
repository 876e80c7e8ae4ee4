#include "tlm/components/signal/SignalSineWave.hpp"

#include <cmath>
#include <numbers>

namespace koppla::tlm {

void SignalSineWave::configure(Configurator& c) {
    c.description("Sine wave: y_A sin(2 pi f (t - t_start - y_offset)) from t_start on");
    c.input("f", "Frequency", "Hz", 1.0, _f);
    c.input("y_A", "Amplitude", "", 1.0, _yA);
    c.input("y_offset", "Phase offset (as a time)", "s", 0.0, _yOffset);
    c.input("t_start", "Start time", "s", 0.0, _tStart);
    c.output("out", "Sine wave output", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalSineWave::step(double time) {
    const double tStart = _tStart();
    if (time < tStart) {
        _out.set(0.0);
        return;
    }
    _out.set(_yA() * std::sin(2.0 * std::numbers::pi * _f() * (time - tStart - _yOffset())));
}

} // namespace koppla::tlm
