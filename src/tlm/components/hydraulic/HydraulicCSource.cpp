#include "tlm/components/hydraulic/HydraulicCSource.hpp"

namespace koppla::tlm {

void HydraulicCSource::configure(Configurator& c) {
    c.description("Hydraulic C-type source: c and Zc of the port from the inputs in_c, in_z");
    c.input("in_c", "Wave variable input", "Pa", 0.0, _c);
    c.input("in_z", "Char. impedance variable input", "N s/m", 0.0, _Zc); // Hopsan's unit string
    c.powerPort("P1", _p1);
    c.disableStartValue("P1", hyd::c);
    c.disableStartValue("P1", hyd::Zc);
}

void HydraulicCSource::initialize() {
    step(_startTime);
}

void HydraulicCSource::step(double) {
    _p1.c() = _c();
    _p1.Zc() = _Zc();
}

} // namespace koppla::tlm
