#include "tlm/components/hydraulic/HydraulicPressureSourceQ.hpp"

namespace koppla::tlm {

void HydraulicPressureSourceQ::configure(Configurator& c) {
    c.description("Pressure source (Q type): the port pressure is the set pressure, the flow "
                  "whatever the connected capacitance takes");
    c.powerPort("P1", _p1);
    c.input("p", "Set pressure", "Pa", 1e5, _p);
}

void HydraulicPressureSourceQ::failZeroImpedance() const {
    fail("port P1 sees a zero characteristic impedance (Zc = 0, e.g. a tank or a C-type pressure "
         "source): the flow (p - c)/Zc is undefined; connect a volume or a line instead");
}

void HydraulicPressureSourceQ::step(double) {
    const double p = _p();
    const double Zc = _p1.Zc();
    // Checked here rather than in initialize(): a C component may set Zc only in its first step.
    if (Zc == 0.0) failZeroImpedance();
    _p1.q() = (p - _p1.c()) / Zc; // from p = c + Zc q
    _p1.p() = p;
}

} // namespace koppla::tlm
