#include "tlm/components/hydraulic/HydraulicTankC.hpp"

namespace koppla::tlm {

void HydraulicTankC::configure(Configurator& c) {
    c.description("Tank: constant pressure, zero characteristic impedance");
    c.powerPort("P1", _p1);
    c.constant("p", "Default pressure", "Pa", 1e5, _p);
    c.startValue("P1", hyd::q, 0.0);
    c.disableStartValue("P1", hyd::p);
    c.disableStartValue("P1", hyd::c);
    c.disableStartValue("P1", hyd::Zc);
}

void HydraulicTankC::initialize() {
    _p1.p() = _p;
    _p1.c() = _p;
    _p1.Zc() = 0.0;
}

void HydraulicTankC::step(double) {}

} // namespace koppla::tlm
