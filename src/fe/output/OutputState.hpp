#pragma once
// The state a writer sees at an output time: plain spans, so that writers need no solver
// (docs/theory/fe-output.md §1). Layouts follow fe/Solver.hpp: 3 values per node (xyz), 6 per
// element (xx yy zz xy yz zx).

#include "fe/Solver.hpp"

#include <cmath>
#include <span>

namespace koppla::fe {

struct OutputState {
    double time = 0.0;                        // s
    std::span<const double> initialPositions; // m, 3 per node
    std::span<const double> positions;        // m, 3 per node
    std::span<const double> velocities;       // m/s, 3 per node
    std::span<const double> stresses;         // Pa, 6 per element (may be empty if not needed)
    std::span<const double> vonMisesMax;      // Pa, 1 per element: the largest so far (or empty)
};

// Von Mises equivalent stress of a Cauchy stress given as xx yy zz xy yz zx, Pa.
inline double vonMises(const double* s) {
    const double dxy = s[0] - s[1], dyz = s[1] - s[2], dzx = s[2] - s[0];
    return std::sqrt(0.5 * (dxy * dxy + dyz * dyz + dzx * dzx) +
                     3.0 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5]));
}

// Output at t = 0, dt, 2 dt, ...: due() when the run has reached the next output time. The k-th
// time is k * dt (no accumulated round-off); a state within 1e-9 dt of it counts as reached.
class OutputSchedule {
  public:
    explicit OutputSchedule(double interval) : _interval(interval) {}
    bool enabled() const { return _interval > 0.0; }
    bool due(double time) const {
        return enabled() && time >= double(_next) * _interval - 1e-9 * _interval;
    }
    // After writing at `time`: the next output is the first multiple of dt beyond it.
    void advance(double time) {
        while (double(_next) * _interval - 1e-9 * _interval <= time) ++_next;
    }
    double interval() const { return _interval; }

  private:
    double _interval;
    long long _next = 0;
};

} // namespace koppla::fe
