#include "tlm/components/hydraulic/HydraulicMultiTankC.hpp"

namespace koppla::tlm {

void HydraulicMultiTankC::configure(Configurator& c) {
    c.description("Tank with a multiport: constant pressure, zero characteristic impedance");
    c.powerMultiPort("MP", _mp);
    c.constant("p", "Default pressure", "Pa", 1e5, _p);
    c.disableStartValue("MP", hyd::p);
    c.disableStartValue("MP", hyd::c);
    c.disableStartValue("MP", hyd::Zc);
}

void HydraulicMultiTankC::initialize() {
    // The flow keeps the port's start value (already in each node); nothing changes afterwards.
    for (const auto& node : _mp) {
        node.p() = _p;
        node.c() = _p;
        node.Zc() = 0.0;
    }
}

void HydraulicMultiTankC::step(double) {}

} // namespace koppla::tlm
