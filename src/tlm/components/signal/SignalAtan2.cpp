#include "tlm/components/signal/SignalAtan2.hpp"

#include <cmath>

namespace koppla::tlm {

void SignalAtan2::configure(Configurator& c) {
    c.description("out = atan2(inY, inX)");
    c.input("inY", "", "", 0.0, _inY);
    c.input("inX", "", "", 0.0, _inX);
    c.output("out", "atan2(in)", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalAtan2::step(double) {
    _out.set(std::atan2(_inY(), _inX()));
}

} // namespace koppla::tlm
