#include "tlm/components/signal/SignalJKlatch.hpp"

#include <algorithm>

namespace koppla::tlm {

namespace {
double clamp01(double x) {
    return std::clamp(x, 0.0, 1.0);
}
} // namespace

void SignalJKlatch::configure(Configurator& c) {
    c.description("JK latch: set on setCond, reset on resetCond, toggle on both, else hold");
    c.input("setCond", "On condition", "", 0.0, _set);
    c.input("resetCond", "off condition", "", 0.0, _reset);
    c.output("Qstate", "Logical state", "", _q, 0.0);
    c.output("notQstate", "Logical inverse of state", "", _notQ, 1.0);
}

// The outputs keep their start values until the first step (Hopsan does not write them here).
void SignalJKlatch::initialize() {
    _state = _q.get();
}

// Hopsan's latch is arithmetic on [0, 1] (L = limit to [0, 1]), so intermediate inputs give the
// same numbers:
//   Q = L( L(S (1 - L R)) - L(R (1 - L S)) + L((1 - L Q_old) L(R S)) + L(Q_old L((1 - L R)(1 - L
//   S))) ).
// With 0/1 inputs: S=1,R=0 -> 1; S=0,R=1 -> 0; S=R=1 -> 1 - Q_old (toggle); S=R=0 -> Q_old.
void SignalJKlatch::step(double) {
    const double s = _set(), r = _reset();
    const double sLim = clamp01(s), rLim = clamp01(r);
    const double setTerm = clamp01(s * (1.0 - rLim));
    const double resetTerm = clamp01(r * (1.0 - sLim));
    const double toggleTerm = clamp01((1.0 - clamp01(_state)) * clamp01(r * s));
    const double holdTerm = clamp01(_state * clamp01((1.0 - rLim) * (1.0 - sLim)));
    _state = clamp01(setTerm - resetTerm + toggleTerm + holdTerm);
    _q.set(_state);
    _notQ.set(1.0 - _state);
}

} // namespace koppla::tlm
