#include "tlm/components/signal/SignalConstant.hpp"

namespace koppla::tlm {

void SignalConstant::configure(Configurator& c) {
    c.description("Constant: the output holds its start value");
    c.output("y", "Constant value", "", _y, 1.0);
}

void SignalConstant::step(double) {}

} // namespace koppla::tlm
