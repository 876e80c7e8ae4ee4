#include "tlm/components/hydraulic/HydraulicMultiPressureSourceC.hpp"

namespace koppla::tlm {

void HydraulicMultiPressureSourceC::configure(Configurator& c) {
    c.description("Pressure source (C type) with a multiport: every connection gets the set "
                  "pressure");
    c.powerMultiPort("MP", _mp);
    c.input("p", "Default pressure", "Pa", 1e5, _p);
    c.disableStartValue("MP", hyd::p);
    c.disableStartValue("MP", hyd::c);
    c.disableStartValue("MP", hyd::Zc);
}

void HydraulicMultiPressureSourceC::initialize() {
    // The flow keeps the port's start value (already in each node); p and c are overridden.
    const double p = _p();
    for (const auto& node : _mp) {
        node.p() = p;
        node.c() = p;
        node.Zc() = 0.0;
    }
}

void HydraulicMultiPressureSourceC::step(double) {
    const double p = _p();
    for (const auto& node : _mp) {
        node.c() = p;
        node.Zc() = 0.0;
    }
}

} // namespace koppla::tlm
