#include "tlm/components/hydraulic/HydraulicDummyC.hpp"

namespace koppla::tlm {

void HydraulicDummyC::configure(Configurator& c) {
    c.description("Benchmark component, C-type: its step time is proportional to the input");
    c.input("in", "Number of loop iterations per step (the load)", "", 0.0, _in);
    c.optionalPowerPort("P1", _p1);
}

void HydraulicDummyC::initialize() {}

// As Hopsan: only the wave variable is written (the impedance keeps its start value).
void HydraulicDummyC::step(double) {
    _p1.c() = benchmarkLoad(_in());
}

} // namespace koppla::tlm
