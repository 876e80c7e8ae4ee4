#include "tlm/components/signal/SignalFFBandIn.hpp"

#include "tlm/components/signal/SignalBoolean.hpp"

namespace koppla::tlm {

void SignalFFBandIn::configure(Configurator& c) {
    c.description("FFBD AND split: a rising flank on in0 gives one pulse on state, out0 and out1");
    c.input("in0", "Input 0", "", 0.0, _in0);
    c.output("state", "State activated", "", _state, 0.0);
    c.output("out0", "exiting to alt 0", "", _out0, 0.0);
    c.output("out1", "exiting to alt 0", "", _out1, 0.0);
}

// The flank is taken against in0's start value; state and out0 start from their start values.
void SignalFFBandIn::initialize() {
    _oldState = _state.get();
    _oldIn0 = _in0();
    _oldOut0 = _out0.get();
}

// state = [ 2 rise(in0) + [state old] - [out0 old] > 0.5 ]; out0 = out1 = state. With start
// values 0 a flank gives a one-step pulse (the step after it, out0 old clears the state).
void SignalFFBandIn::step(double) {
    const double in0 = _in0();
    const double state = onPositive(-0.5 + 2.0 * onPositive(-0.5 + in0 - _oldIn0) -
                                    onPositive(-0.5 + _oldOut0) + onPositive(-0.5 + _oldState));
    _oldState = state;
    _oldIn0 = in0;
    _oldOut0 = state;
    _state.set(state);
    _out0.set(state);
    _out1.set(state);
}

} // namespace koppla::tlm
