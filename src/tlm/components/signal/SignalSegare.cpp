#include "tlm/components/signal/SignalSegare.hpp"

#include <cmath>

namespace koppla::tlm {

namespace {

// The height x into a circle of diameter d, limited to [0, d] (Hopsan's segare/dxSegare).
double limitHeight(double x, double d) {
    return x < 0.0 ? 0.0 : (x > d ? d : x);
}

} // namespace

void SignalSegare::configure(Configurator& c) {
    c.description("Area of the circle segment of height x (x limited to [0, diameter])");
    c.input("x", "Segment height", "", 0.0, _x);
    c.input("diameter", "Circle diameter", "", 0.0, _diameter);
    c.output("area", "Segment area", "", _area);
    c.disableStartValue("area", sig::value);
}

// A = (d^2/4) acos(1 - 2x/d) - (d/2)(d - 2x) sqrt((d - x) x / d^2), which Hopsan writes as
// -(d (2 (d - 2x) sqrt((d - x) x / d^2) - d acos(1 - 2x/d))) / 4; kept in that form.
void SignalSegare::step(double) {
    const double d = _diameter(), x = limitHeight(_x(), d);
    _area.set(-(d * (2.0 * (d - 2.0 * x) * std::sqrt(((d - x) * x) / (d * d)) -
                     d * std::acos(1.0 - (2.0 * x) / d))) /
              4.0);
}

} // namespace koppla::tlm
