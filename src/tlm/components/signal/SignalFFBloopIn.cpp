#include "tlm/components/signal/SignalFFBloopIn.hpp"

#include "tlm/components/signal/SignalBoolean.hpp"

namespace koppla::tlm {

void SignalFFBloopIn::configure(Configurator& c) {
    c.description("FFBD loop entry: exiting pulses after a rising flank on in0 or in1");
    c.input("in0", "Input 0", "", 0.0, _in0);
    c.input("in1", "Input 1", "", 0.0, _in1);
    c.output("state", "State activated", "", _state, 0.0);
    c.output("exiting", "exiting to alt 0", "", _exiting, 0.0);
}

// The flanks are taken against the inputs' start values. Hopsan leaves the two branch states
// uninitialised (whatever the memory held); they start at 0 here.
void SignalFFBloopIn::initialize() {
    _oldIn0 = _in0();
    _oldIn1 = _in1();
    _oldExiting = _exiting.get();
    _oldState0 = 0.0;
    _oldState1 = 0.0;
}

// The same equations as SignalFFBor: branch k is set by a rising flank of in_k and cleared by
// the previous step's exiting pulse; exiting = s0 old OR s1 old; state = s0 OR s1.
void SignalFFBloopIn::step(double) {
    const double in0 = _in0(), in1 = _in1();
    const double state0 =
        onPositive(-0.5 - onPositive(-0.5 + _oldExiting) + 2.0 * onPositive(-0.5 + in0 - _oldIn0) +
                   onPositive(-0.5 + _oldState0));
    const double state1 =
        onPositive(-0.5 - onPositive(-0.5 + _oldExiting) + 2.0 * onPositive(-0.5 + in1 - _oldIn1) +
                   onPositive(-0.5 + _oldState1));
    const double exiting = onPositive(-0.5 + _oldState0 + _oldState1);
    const double state = onPositive(-0.5 + onPositive(-0.5 + state0) + onPositive(-0.5 + state1));
    _oldState0 = state0;
    _oldState1 = state1;
    _oldIn0 = in0;
    _oldIn1 = in1;
    _oldExiting = exiting;
    _state.set(state);
    _exiting.set(exiting);
}

} // namespace koppla::tlm
