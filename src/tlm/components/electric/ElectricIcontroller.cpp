#include "tlm/components/electric/ElectricIcontroller.hpp"

#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

namespace koppla::tlm {

void ElectricIcontroller::configure(Configurator& c) {
    c.description("Current controller (DC/DC converter with a current set point), Q-type");
    c.powerPort("Pel1", _p1);
    c.powerPort("Pel2", _p2);
    // Hopsan's descriptions and unit strings (iref is a current in A).
    c.input("iref", "Conductivity (1/resistance)", "A/V", 0.0, _iref);
    c.input("resist", "loss resistans (at 1)", "Resistance", 0.01, _resist);
    c.input("wf", "controller break frequency", "rad/s", 10.0, _wf);
    c.input("umin", "minimum voltage difference", "V", 1.0, _umin);
    c.input("imax", "i max limit", "A", 10000.0, _imax);
    c.input("imin", "i min limit", "A", 0.01, _imin);
    c.input("umax", "u max limit", "V", 1000.0, _umax);
}

// The part of the Tustin low-pass filter of i1 that the next step takes from this one.
double ElectricIcontroller::delayedPart(double iref) const {
    const double dt = _timestep, w = _wfc;
    const double l = limit(_u1 - _u2, _uminc, _umaxc);
    return (iref * dt * w * (_u1 - _u2) - 2.0 * _i1 * l + _i1 * dt * w * l) /
           (2.0 * l + dt * w * l);
}

void ElectricIcontroller::initialize() {
    _R = _resist();
    _wfc = _wf();
    _uminc = _umin();
    _umaxc = _umax();
    if (!(_uminc > 0.0)) fail("umin must be positive (it divides), got {}", _uminc);
    if (_umaxc < _uminc) fail("umax ({}) must not be below umin ({})", _umaxc, _uminc);
    _u1 = _p1.U();
    _i1 = _p1.I();
    _u2 = _p2.U();
    _i2 = _p2.I();
    _delayed = delayedPart(_iref());
}

// The controlled current follows the set point through a first-order filter of break frequency
// wf (Tustin): i1' = wf (-iref r - i1), r = (u1 - u2)/limit(u1 - u2, umin, umax); the output
// side delivers the input power less the loss: u2 i2 = -i1 (u1 + resist i1) with u1, u2 limited
// to [umin, umax] in that balance; the ports are u_k = c_k + Zc_k i_k. Two damped Newton
// iterations from the previous step's solution (Hopsan's generated code). imax and imin are
// declared by Hopsan but not used.
void ElectricIcontroller::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double iref = _iref(), dt = _timestep, R = _R, umin = _uminc, umax = _umaxc;
    const double K = iref * dt * _wfc / (2.0 + dt * _wfc);
    std::array<double, 4> s{_i1, _i2, _u1, _u2};
    for (int iter = 1; iter <= 2; ++iter) {
        const double i1 = s[0], i2 = s[1], u1 = s[2], u2 = s[3];
        const double l12 = limit(u1 - u2, umin, umax), dl12 = dxLimit(u1 - u2, umin, umax);
        const double l1 = limit(u1, umin, umax), dl1 = dxLimit(u1, umin, umax);
        const double l2 = limit(u2, umin, umax), dl2 = dxLimit(u2, umin, umax);
        std::array<double, 4> F{
            i1 + K * (u1 - u2) / l12 + _delayed,
            i2 + i1 * (i1 * R + l1) / l2,
            -c1 + u1 - i1 * Zc1,
            -c2 + u2 - i2 * Zc2,
        };
        const double j02 = -K * (u1 - u2) * dl12 / (l12 * l12) + K / l12;
        NewtonMatrix<4> J{};
        J[0] = {1.0, 0.0, j02, -j02};
        J[1] = {i1 * R / l2 + (i1 * R + l1) / l2, 1.0, i1 * dl1 / l2,
                -i1 * dl2 * (i1 * R + l1) / (l2 * l2)};
        J[2] = {-Zc1, 0.0, 1.0, 0.0};
        J[3] = {0.0, -Zc2, 0.0, 1.0};
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
    }
    _i1 = s[0];
    _i2 = s[1];
    _u1 = s[2];
    _u2 = s[3];
    _delayed = delayedPart(iref);
    _p1.U() = _u1;
    _p1.I() = _i1;
    _p2.U() = _u2;
    _p2.I() = _i2;
}

} // namespace koppla::tlm
