#include "tlm/components/mechanic/MechanicRotationalInertiaWithCoulombFriction.hpp"

namespace koppla::tlm {

void MechanicRotationalInertiaWithCoulombFriction::configure(Configurator& c) {
    c.description("Rotational inertia with viscous and Coulomb friction and angle limits, Q-type");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.input("J", "Inertia", "kgm^2", 1.0, _J);
    c.input("B", "Viscous Friction Coefficient", "Nms/rad", 10.0, _B);
    c.constant("t_s", "Static Friction Torque", "Nm", 50.0, _ts);
    c.constant("t_k", "Kinetic Friction Torque", "Nm", 45.0, _tk);
    c.input("a_min", "Minimum Angle of Port P2", "rad", -1.0e300, _aMin);
    c.input("a_max", "Maximum Angle of Port P2", "rad", 1.0e300, _aMax);
}

// The friction torques per unit inertia are fixed at the start with the start J (Hopsan); the
// delayed input starts as T1 - T2 (not divided by J), as in Hopsan.
void MechanicRotationalInertiaWithCoulombFriction::initialize() {
    const double J = _J();
    if (!(J > 0.0)) fail("J must be positive, got {}", J);
    _integrator.initialize(_timestep, 0.0, _ts / J, _tk / J, _p1.T() - _p2.T(), _p2.a(), _p2.w());
}

void MechanicRotationalInertiaWithCoulombFriction::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double J = _J();
    _integrator.setDamping((_B() + Zc1 + Zc2) / J * _timestep);
    _integrator.integrate((c1 - c2) / J);
    double w2 = _integrator.velocity();
    double a2 = _integrator.position();
    // Angle limits stop the inertia (w = 0); the history restarts with the current input.
    if (a2 < _aMin()) {
        a2 = _aMin();
        w2 = 0.0;
        _integrator.initializeValues((c1 - c2) / J, a2, w2);
    }
    if (a2 > _aMax()) {
        a2 = _aMax();
        w2 = 0.0;
        _integrator.initializeValues((c1 - c2) / J, a2, w2);
    }
    const double w1 = -w2;
    _p1.T() = c1 + Zc1 * w1;
    _p1.a() = -a2;
    _p1.w() = w1;
    _p2.T() = c2 + Zc2 * w2;
    _p2.a() = a2;
    _p2.w() = w2;
}

} // namespace koppla::tlm
