#include "tlm/components/mechanic/MechanicRotationalInertiaWithSingleGear.hpp"

namespace koppla::tlm {

void MechanicRotationalInertiaWithSingleGear::configure(Configurator& c) {
    c.description("Rotational inertia with a single gear (reversing) between its ports, Q-type");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.input("omega", "Gear ratio", "-", 1.0, _omega);
    c.input("B", "Viscous Friction", "Nms/rad", 10.0, _B);
    c.constant("J", "Moment of Inertia", "kgm^2", 0.1, _J);
}

void MechanicRotationalInertiaWithSingleGear::initialize() {
    if (!(_J > 0.0)) fail("J must be positive, got {}", _J);
    const double U = -_omega(), B = _B();
    const double u = U * _p1.T() - _p2.T();
    const double numA[3] = {1.0, 0.0, 0.0};
    const double denA[3] = {0.0, B, _J};
    const double numW[2] = {1.0, 0.0};
    const double denW[2] = {B, _J};
    _filterA.initialize(_timestep, numA, denA, u, _p2.a(), -kHuge, kHuge, _p2.w());
    _filterW.initialize(_timestep, numW, denW, u, _p2.w());
}

// With U = -omega: J w2' + (B + U^2 Zc1 + Zc2) w2 = U c1 - c2, w1 = -U w2 = omega w2,
// a1 = omega a2 (MechanicRotationalInertiaWithGearRatio with the ratio's sign reversed).
void MechanicRotationalInertiaWithSingleGear::step(double) {
    const double U = -_omega(), c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double b = _B() + U * U * Zc1 + Zc2;
    const double denA[3] = {0.0, b, _J};
    const double denW[2] = {b, _J};
    _filterA.setDen(denA);
    _filterW.setDen(denW);
    const double u = U * c1 - c2;
    const double a2 = _filterA.update(u);
    const double w2 = _filterW.update(u);
    const double w1 = -w2 * U;
    _p1.T() = c1 + Zc1 * w1;
    _p1.a() = -a2 * U;
    _p1.w() = w1;
    _p2.T() = c2 + Zc2 * w2;
    _p2.a() = a2;
    _p2.w() = w2;
}

} // namespace koppla::tlm
