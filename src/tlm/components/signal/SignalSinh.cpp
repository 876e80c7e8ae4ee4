#include "tlm/components/signal/SignalSinh.hpp"

#include <cmath>

namespace koppla::tlm {

void SignalSinh::configure(Configurator& c) {
    c.description("out = sinh(in)");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "sinh(in)", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalSinh::step(double) {
    _out.set(std::sinh(_in()));
}

} // namespace koppla::tlm
