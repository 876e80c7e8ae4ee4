#include "tlm/components/electric/ElectricPWMdceq.hpp"

#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

namespace koppla::tlm {

void ElectricPWMdceq::configure(Configurator& c) {
    c.description("Averaged PWM DC/DC converter, Q-type: u2 = tfac u10, power through");
    c.powerPort("Pel1", _p1);
    c.powerPort("Pel2", _p2);
    c.input("tfac", "Tc/Tp (time fraction on)", "", 1.0, _tfac);
    c.input("resist0", "loss resistans (at 2)", "Resistance", 0.01, _resist0);
    c.input("resist1", "loss resistans (at 2)", "Resistance", 10.0, _resist1);
    c.input("umin", "minimum voltage difference", "V", 0.01, _umin);
    c.input("umax", "u max limit", "V", 1000.0, _umax);
    c.output("uel10", "middle voltage", "V", _uel10);
}

void ElectricPWMdceq::initialize() {
    _R0 = _resist0();
    _R1 = _resist1();
    _uminc = _umin();
    _umaxc = _umax();
    if (!(_uminc > 0.0)) fail("umin must be positive (it divides), got {}", _uminc);
    if (_umaxc < _uminc) fail("umax ({}) must not be below umin ({})", _umaxc, _uminc);
    _u1 = _p1.U();
    _i1 = _p1.I();
    _u2 = _p2.U();
    _i2 = _p2.I();
    _u10 = _uel10.get();
}

// With t = limit(tfac, 0, 1): u2 = t u10, u1 = u10 - i1 (t resist0 + (1 - t) resist1),
// i1 u10 = -i2 u2 (power through, the voltages limited to [umin, umax] in that balance),
// u1 = c1 + Zc1 i1, u2 = c2 + Zc2 i2. Two damped Newton iterations from the previous step's
// solution (Hopsan's generated code). As Hopsan, port 2 is solved as i2 = (u2 - c2)/Zc2: its
// impedance must not be zero.
void ElectricPWMdceq::step(double time) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    if (Zc2 == 0.0) fail("port Pel2 sees a zero impedance (an ideal source) at t = {} s", time);
    const double t = limit(_tfac(), 0.0, 1.0), R0 = _R0, R1 = _R1;
    const double umin = _uminc, umax = _umaxc;
    std::array<double, 5> s{_u2, _u10, _i1, _u1, _i2};
    for (int iter = 1; iter <= 2; ++iter) {
        const double u2 = s[0], u10 = s[1], i1 = s[2], u1 = s[3], i2 = s[4];
        const double l2 = limit(u2, umin, umax), dl2 = dxLimit(u2, umin, umax);
        const double l10 = limit(u10, umin, umax), dl10 = dxLimit(u10, umin, umax);
        std::array<double, 5> F{
            u2 - u10 * t,         -i1 * R1 - u1 + u10 + i1 * (R1 - R0) * t,
            i1 + i2 * l2 / l10,   -c1 + u1 - i1 * Zc1,
            i2 + (c2 - u2) / Zc2,
        };
        NewtonMatrix<5> J{};
        J[0] = {1.0, -t, 0.0, 0.0, 0.0};
        J[1] = {0.0, 1.0, -R1 + (R1 - R0) * t, -1.0, 0.0};
        J[2] = {i2 * dl2 / l10, -i2 * dl10 * l2 / (l10 * l10), 1.0, 0.0, l2 / l10};
        J[3] = {0.0, 0.0, -Zc1, 1.0, 0.0};
        J[4] = {-1.0 / Zc2, 0.0, 0.0, 0.0, 1.0};
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
    }
    _u2 = s[0];
    _u10 = s[1];
    _i1 = s[2];
    _u1 = s[3];
    _i2 = s[4];
    _p1.U() = _u1;
    _p1.I() = _i1;
    _p2.U() = _u2;
    _p2.I() = _i2;
    _uel10.set(_u10);
}

} // namespace koppla::tlm
