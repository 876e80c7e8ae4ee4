#include "tlm/components/signal/SignalSRlatch.hpp"

#include <algorithm>

namespace koppla::tlm {

namespace {

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

} // namespace

void SignalSRlatch::configure(Configurator& c) {
    c.description("SR latch: set on setCond, reset on resetCond (reset wins), else hold");
    c.input("setCond", "On condition", "", 0.0, _set);
    c.input("resetCond", "Off condition", "", 0.0, _reset);
    c.output("Qstate", "Logical state", "", _q, 0.0);
    c.output("notQstate", "Logical inverse of state", "", _notQ, 1.0);
}

// The outputs keep their start values until the first step (Hopsan does not write them here).
void SignalSRlatch::initialize() { _state = _q.get(); }

// Hopsan's latch is arithmetic on [0, 1] rather than thresholded, so that intermediate inputs
// give the same numbers:
//   Q = lim( lim(S (1 - lim R)) - lim(R (1 - lim S)) + lim(Q_old lim((1 - lim R)(1 - lim S))) ).
// With 0/1 inputs: S=1,R=0 -> 1; S=0,R=1 -> 0; S=R=1 -> 0; S=R=0 -> Q_old.
void SignalSRlatch::step(double) {
    const double s = _set(), r = _reset();
    const double sLim = clamp01(s), rLim = clamp01(r);
    const double setTerm = clamp01(s * (1.0 - rLim));
    const double resetTerm = clamp01(r * (1.0 - sLim));
    const double holdTerm = clamp01(_state * clamp01((1.0 - rLim) * (1.0 - sLim)));
    _state = clamp01(setTerm - resetTerm + holdTerm);
    _q.set(_state);
    _notQ.set(1.0 - _state);
}

} // namespace koppla::tlm
