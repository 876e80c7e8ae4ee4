#include "tlm/components/signal/SignalSaturation.hpp"

namespace koppla::tlm {

void SignalSaturation::configure(Configurator& c) {
    c.description("Saturation: in limited to [y_lower, y_upper]");
    c.input("in", "Input", "", 0.0, _in);
    c.input("y_upper", "Upper limit", "", 1.0, _yUpper);
    c.input("y_lower", "Lower limit", "", -1.0, _yLower);
    c.output("out", "Limited input", "", _out);
    c.disableStartValue("out", sig::value);
}

// The upper limit is tested first, as in Hopsan (it decides if the limits cross).
void SignalSaturation::step(double) {
    const double u = _in(), upper = _yUpper(), lower = _yLower();
    _out.set(u > upper ? upper : u < lower ? lower : u);
}

} // namespace koppla::tlm
