#include "tlm/components/signal/SignalFloor.hpp"

#include <cmath>

namespace koppla::tlm {

void SignalFloor::configure(Configurator& c) {
    c.description("out = floor(in)");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "floor(in)", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalFloor::step(double) {
    _out.set(std::floor(_in()));
}

} // namespace koppla::tlm
