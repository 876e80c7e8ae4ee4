#include "tlm/components/signal/SignalFFBorIn.hpp"

#include "tlm/components/signal/SignalBoolean.hpp"

namespace koppla::tlm {

void SignalFFBorIn::configure(Configurator& c) {
    c.description("FFBD OR split: a rising flank on in0 pulses out0, or out1 while divert is true");
    c.input("in0", "Input 0", "", 0.0, _in0);
    c.input("divert", "Input 0", "", 0.0, _divert);
    c.output("state", "State activated", "", _state, 0.0);
    c.output("out0", "exiting to alt 0", "", _out0, 0.0);
    c.output("out1", "exiting to alt 0", "", _out1, 0.0);
}

// The flank is taken against in0's start value; state and outputs start from their start values.
void SignalFFBorIn::initialize() {
    _oldState = _state.get();
    _oldIn0 = _in0();
    _oldOut0 = _out0.get();
    _oldOut1 = _out1.get();
}

// state = [ 2 rise(in0) + [state old] - [out0 old + out1 old] > 0.5 ]: a rising flank sets it
// and the step after an output pulse clears it; out0 = state while divert is false, out1 = state
// while it is true (Hopsan's onPositive(0.5 - divert) and onPositive(divert - 0.5)).
void SignalFFBorIn::step(double) {
    const double in0 = _in0(), divert = _divert();
    const double state =
        onPositive(-0.5 + 2.0 * onPositive(-0.5 + in0 - _oldIn0) -
                   onPositive(-0.5 + _oldOut0 + _oldOut1) + onPositive(-0.5 + _oldState));
    const double out0 = state * onPositive(0.5 - divert);
    const double out1 = state * onPositive(-0.5 + divert);
    _oldState = state;
    _oldIn0 = in0;
    _oldOut0 = out0;
    _oldOut1 = out1;
    _state.set(state);
    _out0.set(out0);
    _out1.set(out1);
}

} // namespace koppla::tlm
