#include "tlm/components/hydraulic/HydraulicFlowSourceQ.hpp"

namespace koppla::tlm {

void HydraulicFlowSourceQ::configure(Configurator& c) {
    c.description("Flow source (Q type): the set flow leaves the port whatever the pressure");
    c.powerPort("P1", _p1);
    c.input("q", "Set flow", "m^3/s", 1e-3, _q);
}

void HydraulicFlowSourceQ::step(double) {
    const double q = _q();
    const double p = _p1.c() + _p1.Zc() * q; // TLM boundary equation
    _p1.p() = p < 0.0 ? 0.0 : p;             // no negative pressure (the flow is kept)
    _p1.q() = q;
}

} // namespace koppla::tlm
