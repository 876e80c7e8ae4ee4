#include "tlm/components/electric/ElectricInductance.hpp"

namespace koppla::tlm {

void ElectricInductance::configure(Configurator& c) {
    c.description("Inductor, Q-type: L dI/dt = U1 - U2 (trapezoidal)");
    c.powerPort("Pel1", _p1);
    c.powerPort("Pel2", _p2);
    c.input("Induct", "Inductance", "A/(Vs)", 0.1, _L); // Hopsan's unit string (it is V s/A)
}

void ElectricInductance::initialize() {
    _induct = _L();
    if (!(_induct > 0.0)) fail("Induct must be positive, got {}", _induct);
    const double k = _timestep / (2.0 * _induct);
    _delayed = -_p2.I() - k * (_p1.U() - _p2.U());
}

// I2[n] = I2[n-1] + dt/(2L) (U1 - U2)[n] + dt/(2L) (U1 - U2)[n-1] with U1 = c1 - Zc1 I2,
// U2 = c2 + Zc2 I2, solved in closed form. Hopsan solves the same linear equations with two
// damped Newton steps from the previous solution: the first is exact, the second moves by
// round-off only.
void ElectricInductance::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double k = _timestep / (2.0 * _induct);
    const double i2 = (k * (c1 - c2) - _delayed) / (1.0 + k * (Zc1 + Zc2));
    const double u1 = c1 - i2 * Zc1, u2 = c2 + i2 * Zc2;
    _delayed = -i2 - k * (u1 - u2);
    _p1.U() = u1;
    _p1.I() = -i2;
    _p2.U() = u2;
    _p2.I() = i2;
}

} // namespace koppla::tlm
