#include "tlm/components/hydraulic/HydraulicPressureSourceC.hpp"

namespace koppla::tlm {

void HydraulicPressureSourceC::configure(Configurator& c) {
    c.description("Pressure source (C type): the port pressure follows the set pressure");
    c.input("p", "Set pressure", "Pa", 1e5, _p);
    c.powerPort("P1", _p1);
    c.startValue("P1", hyd::q, 0.0);
    c.disableStartValue("P1", hyd::p);
    c.disableStartValue("P1", hyd::c);
    c.disableStartValue("P1", hyd::Zc);
}

void HydraulicPressureSourceC::initialize() {
    _p1.p() = _p();
    step(_startTime);
}

void HydraulicPressureSourceC::step(double) {
    _p1.c() = _p();
    _p1.Zc() = 0.0;
}

} // namespace koppla::tlm
