#include "tlm/components/signal/SignalStaircase.hpp"

#include <algorithm>
#include <cmath>

namespace koppla::tlm {

void SignalStaircase::configure(Configurator& c) {
    c.description("Staircase: a step of H_step every W_step seconds from T_start on");
    c.input("T_start", "Start Time", "s", 0.0, _tStart);
    c.input("H_step", "Step Height", "", 1.0, _hStep);
    c.input("W_step", "Step Width", "s", 1.0, _wStep);
    c.output("out", "Stair case output", "", _out, 0.0);
}

// out keeps its start value until the first step (Hopsan's initialize() is empty). Half a time
// step (or half a stair, if shorter) is added so that a stair edge on a sample time is taken at
// that sample despite the accumulated time's rounding.
void SignalStaircase::step(double time) {
    const double width = _wStep();
    const double shifted = time - _tStart() + 0.5 * std::min(_timestep, width);
    _out.set(_hStep() * std::floor(std::max(0.0, shifted) / width));
}

} // namespace koppla::tlm
