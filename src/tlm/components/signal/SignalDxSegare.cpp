#include "tlm/components/signal/SignalDxSegare.hpp"

#include <cmath>

namespace koppla::tlm {

namespace {

// The height x into a circle of diameter d, limited to [0, d] (Hopsan's segare/dxSegare).
double limitHeight(double x, double d) {
    return x < 0.0 ? 0.0 : (x > d ? d : x);
}

} // namespace

void SignalDxSegare::configure(Configurator& c) {
    c.description("Width of the circle segment of height x, the derivative of its area (x limited "
                  "to [0, diameter])");
    c.input("x", "Segment height", "", 0.0, _x);
    c.input("diameter", "Circle diameter", "", 0.0, _diameter);
    c.output("width", "Width", "", _width);
    c.disableStartValue("width", sig::value);
}

void SignalDxSegare::step(double) {
    const double d = _diameter(), x = limitHeight(_x(), d);
    _width.set(2.0 * std::sqrt((d - x) * x));
}

} // namespace koppla::tlm
