#pragma once
// The spool of Hopsan's directional valves (2/2, 3/3, 4/3): the demanded position is clamped to
// [xMin, xMax], then passes the 2nd-order low-pass xv = in / (s^2/wh^2 + 2 dh/wh s + 1), whose
// output is clamped to the same range (the range at the start).

#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

class ValveSpool {
public:
    void initialize(double dt, double omegaH, double deltaH, double xStart, double xMin, double xMax) {
        const double num[3] = {1.0, 0.0, 0.0};
        const double den[3] = {1.0, 2.0 * deltaH / omegaH, 1.0 / (omegaH * omegaH)};
        const double x0 = limit(xStart, xMin, xMax);
        _filter.initialize(dt, num, den, x0, x0, xMin, xMax);
    }
    double update(double demand, double xMin, double xMax) {
        return _filter.update(limit(demand, xMin, xMax));
    }

private:
    SecondOrderTransferFunction _filter;
};

} // namespace koppla::tlm
