#include "tlm/components/signal/SignalHysteresis.hpp"

namespace koppla::tlm {

void SignalHysteresis::configure(Configurator& c) {
    c.description("Hysteresis (backlash) of width y_h");
    c.input("in", "", "", 0.0, _in);
    c.input("y_h", "Width of the Hysteresis", "", 1.0, _width);
    c.output("out", "", "", _out);
    c.disableStartValue("out", sig::value);
}

// Starts at out = in (Hopsan writes the output here).
void SignalHysteresis::initialize() {
    _previous = _in();
    _out.set(_previous);
}

// out = the previous output limited to [in - y_h/2, in + y_h/2] (Hopsan's ValveHysteresis).
void SignalHysteresis::step(double) {
    const double in = _in(), half = _width() / 2.0;
    double out = _previous;
    if (out < in - half)
        out = in - half;
    else if (out > in + half)
        out = in + half;
    _previous = out;
    _out.set(out);
}

} // namespace koppla::tlm
