#include "tlm/components/mechanic/MechanicVelocityTransformer.hpp"

namespace koppla::tlm {

void MechanicVelocityTransformer::configure(Configurator& c) {
    c.description("Velocity source: imposes v (and x, integrated from v unless connected)");
    c.powerPort("Pm1", _pm1);
    c.input("v", "Generated Velocity", "m/s", 0.0, _v);
    c.input("x", "Generated Position", "m", 0.0, _x);
    c.constant("m_e", "Equivalent Mass", "kg", 10.0, _me);
}

void MechanicVelocityTransformer::initialize() {
    _xConnected = isConnected("x");
    const double v = _v();
    _position.initialize(_timestep, v, _x());
    _pm1.me() = _me;
    _pm1.f() = _pm1.c() + _pm1.Zc() * v;
    _pm1.x() = _x();
    _pm1.v() = v;
}

void MechanicVelocityTransformer::step(double) {
    const double v = _v();
    const double x = _xConnected ? _x() : _position.update(v);
    _pm1.f() = _pm1.c() + _pm1.Zc() * v;
    _pm1.x() = x;
    _pm1.v() = v;
}

} // namespace koppla::tlm
