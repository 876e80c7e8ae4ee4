#include "tlm/components/mechanic/MechanicMultiPortTranslationalMass.hpp"

#include <algorithm>

namespace koppla::tlm {

void MechanicMultiPortTranslationalMass::configure(Configurator& c) {
    c.description("Translational mass with multiports, viscous friction and end stops, Q-type");
    c.powerMultiPort("P1", _p1);
    c.powerMultiPort("P2", _p2);
    c.input("m", "Mass", "kg", 100.0, _m);
    c.input("B", "Viscous Friction", "Ns/m", 10.0, _B);
    c.input("x_min", "Minimum Position of Port P2", "m", -1.0e300, _xMin);
    c.input("x_max", "Maximum Position of Port P2", "m", 1.0e300, _xMax);
}

void MechanicMultiPortTranslationalMass::initialize() {
    if (const std::string error = _ports.start(_p1, _p2); !error.empty()) fail("{}", error);
    if (!(_m() > 0.0)) fail("m must be positive, got {}", _m());
    _integrator.initialize(_timestep, 0.0, 0.0, _ports.startX2(), _p2.front().v());
    for (const auto& n : _p1) n.me() = _m();
    for (const auto& n : _p2) n.me() = _m();
}

void MechanicMultiPortTranslationalMass::step(double) {
    double c1, Zc1, c2, Zc2;
    TranslationalMultiPorts::sum(_p1, c1, Zc1);
    TranslationalMultiPorts::sum(_p2, c2, Zc2);
    const double m = _m();
    _integrator.setDamping((_B() + Zc1 + Zc2) / m * _timestep);
    _integrator.integrate((c1 - c2) / m);
    double v2 = _integrator.velocity();
    double x2 = _integrator.position();
    // End stops keep a velocity pointing away from the stop; the history restarts with u = 0.
    if (x2 < _xMin()) {
        x2 = _xMin();
        v2 = std::max(0.0, v2);
        _integrator.initialize(_timestep, 0.0, 0.0, x2, v2);
    }
    if (x2 > _xMax()) {
        x2 = _xMax();
        v2 = std::min(0.0, v2);
        _integrator.initialize(_timestep, 0.0, 0.0, x2, v2);
    }
    _ports.write(_p1, _p2, x2, v2, m);
}

} // namespace koppla::tlm
