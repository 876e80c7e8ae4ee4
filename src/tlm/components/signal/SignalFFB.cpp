#include "tlm/components/signal/SignalFFB.hpp"

#include "tlm/components/signal/SignalBoolean.hpp"

namespace koppla::tlm {

void SignalFFB::configure(Configurator& c) {
    c.description("FFBD block: a state set by a rising flank, reset by exit or leave");
    c.input("set", "On trigger", "", 0.0, _set);
    c.input("exit", "Off trigger, jump to 0 ,signal to next block", "", 0.0, _exit);
    c.input("exitb", "Off trigger, jump to 0 ,signal to next block", "", 0.0, _exitb);
    c.input("leave", "Off trigger, jump to 0", "", 0.0, _leave);
    c.output("state", "State activated", "", _state, 0.0);
    c.output("exiting", "jumping to alt 0", "", _exiting, 0.0);
    c.output("exitingb", "jumping to alt 0", "", _exitingb, 0.0);
}

// The flanks are taken against the inputs' start values; the state starts from its start value.
void SignalFFB::initialize() {
    _oldState = _state.get();
    _oldSet = _set();
    _oldExit = _exit();
    _oldLeave = _leave();
}

// state = [ 2 rise(set) + [old state] - rise(exit + exitb against old exit) - rise(leave) > 0.5 ],
// [x] = onPositive(x - 0.5), rise(x) = [x - x_old]: a rising set wins over a leaving flank.
// exiting = old state AND rise(exit); exitingb = exiting. exitb's own flank is not tracked
// (Hopsan compares exit + exitb with the old exit alone).
void SignalFFB::step(double) {
    const double set = _set(), exit = _exit(), exitb = _exitb(), leave = _leave();
    const double state = onPositive(
        -0.5 - onPositive(-0.5 + exit + exitb - _oldExit) - onPositive(-0.5 + leave - _oldLeave) +
        onPositive(-0.5 + _oldState) + 2.0 * onPositive(-0.5 - _oldSet + set));
    const double exiting = _oldState * onPositive(-0.5 + exit - _oldExit);
    _oldState = state;
    _oldSet = set;
    _oldExit = exit;
    _oldLeave = leave;
    _state.set(state);
    _exiting.set(exiting);
    _exitingb.set(exiting);
}

} // namespace koppla::tlm
