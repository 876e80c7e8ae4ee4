#include "tlm/components/mechanic/MechanicSwashPlate.hpp"

#include <cmath>
#include <numbers>

namespace koppla::tlm {

void MechanicSwashPlate::configure(Configurator& c) {
    c.description("Swash plate driving the pistons on its multiport, Q-type");
    c.input("r", "Swivel Radius", "m", 0.05, _r);
    // Hopsan declares the angle offset with the unit m; kept.
    c.input("theta_offset", "Angle Offset", "m", 0.0, _offset);
    c.input("angle", "Angle", "rad", 0.0, _angle);
    c.input("movement", "Angular velocity", "rad/s", 0.0, _movement);
    c.output("torque", "Torque", "Nm", _torque);
    c.powerMultiPort("P1", _p1);
}

// As Hopsan: the rotation starts at 0, and every connection's node data (f, x, v, c, Zc) is set
// to 0 here (Hopsan fetches them with a default value, which overwrites the start values and the
// C component's first c and Zc), the equivalent mass to 0.02 kg; so the pistons stroke about 0.
void MechanicSwashPlate::initialize() {
    if (_p1.empty()) fail("port P1 is not connected");
    _a1.initialize(_timestep, 0.0, 0.0);
    for (const auto& n : _p1) {
        n.f() = 0.0;
        n.x() = 0.0;
        n.v() = 0.0;
        n.c() = 0.0;
        n.Zc() = 0.0;
        n.me() = 0.02;
    }
    _startX = _p1.front().x();
}

// Piston i of N sits at the phase phi_i = a1 - theta_offset - 2 pi i/N; with the stroke radius
// s = r tan(angle): x_i = x_start + s sin(phi_i), v_i = s cos(phi_i) w, f_i = c_i + Zc_i v_i, and
// the torque sum_i f_i r tan(angle) cos(phi_i), so that torque w = sum_i f_i v_i (lossless).
void MechanicSwashPlate::step(double) {
    const double angle = _angle(), w = _movement(), r = _r(), offset = _offset();
    const double s = r * std::tan(angle);
    const double diff = 2.0 * std::numbers::pi / double(_p1.size());
    const double a1 = _a1.update(w);
    double torque = 0.0;
    for (std::size_t i = 0; i < _p1.size(); ++i) {
        const auto& n = _p1[i];
        const double phi = a1 - offset - diff * double(i);
        const double v = s * std::cos(phi) * w;
        const double f = n.c() + n.Zc() * v;
        torque += f * std::tan(angle) * r * std::cos(phi);
        n.f() = f;
        n.x() = _startX + s * std::sin(phi);
        n.v() = v;
    }
    _torque.set(torque);
}

} // namespace koppla::tlm
