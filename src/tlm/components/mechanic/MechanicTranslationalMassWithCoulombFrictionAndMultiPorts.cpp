#include "tlm/components/mechanic/MechanicTranslationalMassWithCoulombFrictionAndMultiPorts.hpp"

#include <algorithm>

namespace koppla::tlm {

void MechanicTranslationalMassWithCoulombFrictionAndMultiPorts::configure(Configurator& c) {
    c.description("Translational mass with multiports, viscous and Coulomb friction and end "
                  "stops, Q-type");
    c.powerMultiPort("P1", _p1);
    c.powerMultiPort("P2", _p2);
    c.constant("m", "Mass", "kg", 100.0, _m);
    c.input("b", "Viscous Friction Coefficient", "Ns/m", 10.0, _b);
    c.input("f_s", "Static Friction Force", "N", 50.0, _fs);
    c.input("f_k", "Kinetic Friction Force", "N", 45.0, _fk);
    c.input("x_min", "Lower Limit of Position of Port P2", "m", -1.0e300, _xMin);
    c.input("x_max", "Upper Limit of Position of Port P2", "m", 1.0e300, _xMax);
}

void MechanicTranslationalMassWithCoulombFrictionAndMultiPorts::initialize() {
    if (const std::string error = _ports.start(_p1, _p2); !error.empty()) fail("{}", error);
    if (!(_m > 0.0)) fail("m must be positive, got {}", _m);
    // Unlike the single-port mass, the delayed input starts at 0 (Hopsan).
    _integrator.initialize(_timestep, 0.0, _fs() / _m, _fk() / _m, 0.0, _ports.startX2(),
                           _p2.front().v());
    for (const auto& n : _p1) n.me() = _m;
    for (const auto& n : _p2) n.me() = _m;
}

void MechanicTranslationalMassWithCoulombFrictionAndMultiPorts::step(double) {
    double c1, Zc1, c2, Zc2;
    TranslationalMultiPorts::sum(_p1, c1, Zc1);
    TranslationalMultiPorts::sum(_p2, c2, Zc2);
    const double m = _m;
    _integrator.setFriction(_fs() / m, _fk() / m);
    _integrator.setDamping((_b() + Zc1 + Zc2) / m * _timestep);
    _integrator.integrate((c1 - c2) / m);
    double v2 = _integrator.velocity();
    double x2 = _integrator.position();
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
    _ports.write(_p1, _p2, x2, v2, m);
}

} // namespace koppla::tlm
