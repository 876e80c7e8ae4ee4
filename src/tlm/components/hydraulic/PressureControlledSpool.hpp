#pragma once
// The spool of Hopsan's pressure controlled 2/2 and 4/2 valves
// (docs/components/HydraulicPressureControlled22Valve.md): the pilot wave c_pilot moves the
// demanded position linearly from 0 at Fs_min to x_vmax at Fs_max (clamped between), then the
// 2nd-order low-pass xv = in / (s^2/wh^2 + 2 dh/wh s + 1), clamped to [0, x_vmax] with x_vmax of
// the start. The pilot port takes no flow and shows p = c.

#include "tlm/Node.hpp"
#include "tlm/numerics/TransferFunction.hpp"

#include <algorithm>

namespace koppla::tlm {

class PressureControlledSpool {
public:
    // The spool starts at rest at 0 whatever the model's start value of x_v (Hopsan).
    void initialize(double dt, double omegaH, double deltaH, double xvMax) {
        const double num[3] = {1.0, 0.0, 0.0};
        const double den[3] = {1.0, 2.0 * deltaH / omegaH, 1.0 / (omegaH * omegaH)};
        _filter.initialize(dt, num, den, 0.0, 0.0, 0.0, xvMax);
    }
    double update(double cPilot, double FsMin, double FsMax, double xvMax) {
        const double fraction = std::min(1.0, std::max(0.0, (cPilot - FsMin) / (FsMax - FsMin)));
        return _filter.update(fraction * xvMax);
    }

private:
    SecondOrderTransferFunction _filter;
};

inline void holdPilotPort(const HydraulicNode& n) {
    n.p() = n.c();
    n.q() = 0.0;
}

} // namespace koppla::tlm
