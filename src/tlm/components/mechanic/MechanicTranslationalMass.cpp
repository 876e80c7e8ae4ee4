#include "tlm/components/mechanic/MechanicTranslationalMass.hpp"

namespace koppla::tlm {

void MechanicTranslationalMass::configure(Configurator& c) {
    c.description("Translational mass with viscous friction, spring coefficient and end stops");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.constant("m", "Mass", "kg", 100.0, _m);
    c.input("B", "Viscous Friction", "Ns/m", 10.0, _B);
    c.input("k", "Spring Coefficient", "N/m", 0.0, _k);
    c.input("x_min", "Minimum Position of Port P2", "m", -1.0e300, _xMin);
    c.input("x_max", "Maximum Position of Port P2", "m", 1.0e300, _xMax);
}

// Both filters share the denominator coefficients m, b, k; only b = B + Zc1 + Zc2 changes.
void MechanicTranslationalMass::setDamping(double k, double damping) {
    const double denX[3] = {k, damping, _m};
    const double denV[2] = {damping, _m};
    _filterX.setDen(denX);
    _filterV.setDen(denV);
}

void MechanicTranslationalMass::initialize() {
    if (!(_m > 0.0)) fail("m must be positive, got {}", _m);
    if (_xMin() > _xMax()) fail("x_min ({}) is above x_max ({})", _xMin(), _xMax());
    const double v1 = _p1.v(), v2 = _p2.v();
    // P1 and P2 move together, with opposite signs (velocity is positive out of each port).
    if (v1 != -v2)
        fail("start velocities do not match: P1 has {} m/s, P2 has {} m/s (expected v1 = -v2)", v1,
             v2);
    const double x2 = _p2.x();
    _length = _p1.x() + x2;

    const double k = _k(), B = _B();
    const double u = _p1.f() - _p2.f();
    const double numX[3] = {1.0, 0.0, 0.0};
    const double denX[3] = {k, B, _m};
    const double numV[2] = {1.0, 0.0};
    const double denV[2] = {B, _m};
    _filterX.initialize(_timestep, numX, denX, u, x2, -kHuge, kHuge, v2);
    _filterV.initialize(_timestep, numV, denV, u - k * x2, v2);

    _p1.me() = _m;
    _p2.me() = _m;
}

// A perfectly inelastic stop: the mass rests at the limit and both filters restart from there.
// As in Hopsan the velocity filter restarts with input c1 - c2 (not c1 - c2 - k x2).
void MechanicTranslationalMass::stopAt(double x2, double u) {
    _filterX.initializeValues(u, x2);
    _filterV.initializeValues(u, 0.0);
}

void MechanicTranslationalMass::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double k = _k();
    setDamping(k, _B() + Zc1 + Zc2);

    const double u = c1 - c2;
    double x2 = _filterX.update(u);
    double v2 = _filterV.update(u - k * x2);
    const double xMin = _xMin(), xMax = _xMax();
    if (x2 < xMin) {
        x2 = xMin;
        v2 = 0.0;
        stopAt(x2, u);
    }
    if (x2 > xMax) {
        x2 = xMax;
        v2 = 0.0;
        stopAt(x2, u);
    }

    const double v1 = -v2;
    _p1.f() = c1 + Zc1 * v1;
    _p1.x() = _length - x2;
    _p1.v() = v1;
    _p1.me() = _m;
    _p2.f() = c2 + Zc2 * v2;
    _p2.x() = x2;
    _p2.v() = v2;
    _p2.me() = _m;
}

} // namespace koppla::tlm
