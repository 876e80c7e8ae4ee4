#include "tlm/components/hydraulic/HydraulicPlugQ.hpp"

#include <algorithm>

namespace koppla::tlm {

void HydraulicPlugQ::configure(Configurator& c) {
    c.description("Plug, Q-type: q = 0, p = max(c, 0)");
    c.powerPort("P1", _p1);
}

void HydraulicPlugQ::initialize() {
    step(_startTime);
}

void HydraulicPlugQ::step(double) {
    _p1.p() = std::max(_p1.c(), 0.0);
    _p1.q() = 0.0;
}

} // namespace koppla::tlm
