#include "tlm/components/signal/SignalRound.hpp"

#include <cmath>

namespace koppla::tlm {

void SignalRound::configure(Configurator& c) {
    c.description("out = round(in)");
    c.input("in", "", "", 0.0, _in);
    c.output("out", "round(in)", "", _out);
    c.disableStartValue("out", sig::value);
}

void SignalRound::step(double) {
    _out.set(std::round(_in()));
}

} // namespace koppla::tlm
