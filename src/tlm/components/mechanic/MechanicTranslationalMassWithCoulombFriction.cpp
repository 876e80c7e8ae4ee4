#include "tlm/components/mechanic/MechanicTranslationalMassWithCoulombFriction.hpp"

#include <algorithm>

namespace koppla::tlm {

void MechanicTranslationalMassWithCoulombFriction::configure(Configurator& c) {
    c.description("Translational mass with viscous and Coulomb friction and end stops, Q-type");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.constant("m", "Mass", "kg", 100.0, _m);
    c.input("b", "Viscous Friction Coefficient", "Ns/m", 10.0, _b);
    c.input("f_s", "Static Friction Force", "N", 50.0, _fs);
    c.input("f_k", "Kinetic Friction Force", "N", 45.0, _fk);
    c.input("x_min", "Lower Limit of Position of Port P2", "m", -1.0e300, _xMin);
    c.input("x_max", "Upper Limit of Position of Port P2", "m", 1.0e300, _xMax);
}

void MechanicTranslationalMassWithCoulombFriction::initialize() {
    if (!(_m > 0.0)) fail("m must be positive, got {}", _m);
    if (_xMin() > _xMax()) fail("x_min ({}) is above x_max ({})", _xMin(), _xMax());
    // Hopsan only logs a debug message when the start velocities do not satisfy v1 = -v2, and
    // runs from P2's; so does koppla.
    const double v2 = _p2.v();
    _length = _p1.x() + _p2.x();
    // As in Hopsan the delayed input starts as f1 - f2 in newtons (not divided by m); it only
    // matters for a model that starts sliding with non-zero start forces.
    _integrator.initialize(_timestep, 0.0, _fs() / _m, _fk() / _m, _p1.f() - _p2.f(), _p2.x(), v2);
    _p1.me() = _m;
    _p2.me() = _m;
}

void MechanicTranslationalMassWithCoulombFriction::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double m = _m;
    _integrator.setFriction(_fs() / m, _fk() / m);
    _integrator.setDamping((_b() + Zc1 + Zc2) / m * _timestep);
    _integrator.integrate((c1 - c2) / m);
    double v2 = _integrator.velocity();
    double x2 = _integrator.position();
    // End stops keep a velocity pointing away from the stop (Hopsan: max(0, v) at x_min).
    if (x2 < _xMin()) {
        x2 = _xMin();
        v2 = std::max(0.0, v2);
        _integrator.initializeValues(0.0, x2, v2);
    }
    if (x2 > _xMax()) {
        x2 = _xMax();
        v2 = std::min(0.0, v2);
        _integrator.initializeValues(0.0, x2, v2);
    }
    const double v1 = -v2;
    _p1.f() = c1 + Zc1 * v1;
    _p1.x() = _length - x2;
    _p1.v() = v1;
    _p2.f() = c2 + Zc2 * v2;
    _p2.x() = x2;
    _p2.v() = v2;
}

} // namespace koppla::tlm
