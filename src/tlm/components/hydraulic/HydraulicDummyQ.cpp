#include "tlm/components/hydraulic/HydraulicDummyQ.hpp"

namespace koppla::tlm {

void HydraulicDummyQ::configure(Configurator& c) {
    c.description("Benchmark component, Q-type: its step time is proportional to the input");
    c.input("in", "Number of loop iterations per step (the load)", "", 0.0, _in);
    c.optionalPowerPort("P1", _p1);
}

void HydraulicDummyQ::initialize() {}

// As Hopsan: only the pressure is written (the flow keeps its start value).
void HydraulicDummyQ::step(double) {
    _p1.p() = benchmarkLoad(_in());
}

} // namespace koppla::tlm
