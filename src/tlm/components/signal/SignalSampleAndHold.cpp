#include "tlm/components/signal/SignalSampleAndHold.hpp"

namespace koppla::tlm {

void SignalSampleAndHold::configure(Configurator& c) {
    c.description("Samples in at the frequency f_s and holds the value between samples");
    c.input("f_s", "Sampling Frequency", "Hz", 100.0, _fs);
    c.input("in", "", "", 0.0, _in);
    c.output("out", "", "", _out);
    c.disableStartValue("out", sig::value);
}

// out = in at the start; the first step samples again. f_s is read here only (as Hopsan).
void SignalSampleAndHold::initialize() {
    if (!(_fs() > 0.0)) fail("f_s must be positive, got {}", _fs());
    _out.set(_in());
    _nextSample = _startTime;
    _period = 1.0 / _fs();
}

// A sample at the first step at or after each sample time t0 + k/f_s (accumulated, as Hopsan).
void SignalSampleAndHold::step(double time) {
    if (time >= _nextSample) {
        _out.set(_in());
        _nextSample += _period;
    }
}

} // namespace koppla::tlm
