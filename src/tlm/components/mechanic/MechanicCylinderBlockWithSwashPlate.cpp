#include "tlm/components/mechanic/MechanicCylinderBlockWithSwashPlate.hpp"

#include <cmath>
#include <numbers>

namespace koppla::tlm {

void MechanicCylinderBlockWithSwashPlate::configure(Configurator& c) {
    c.description("Cylinder block with swash plate (axial piston machine kinematics), Q-type");
    c.input("B", "Viscous Friction", "Nms/rad", 10.0, _B);
    c.input("r", "Swivel Radius", "m", 0.05, _r);
    c.input("theta_offset", "Angle Offset", "rad", 0.0, _offset); // Hopsan's unit says m
    c.input("angle", "Angle", "rad", 0.0, _angle);
    c.output("torque", "Torque", "Nm", _torque, 0.0);
    c.output("movement", "Angular velocity of the block", "rad/s", _movement, 0.0);
    c.constant("J", "Moment of Inertia of Cylinder Block", "kgm^2", 0.1, _J);
    c.constant("m_p", "Mass of each Piston", "kg", 0.001, _mp);
    c.constant("r_p", "Piston Radius", "m", 0.01, _rp);
    c.powerMultiPort("P1", _p1, "Pistons, in order round the block");
    c.powerPort("P2", _p2, "Shaft");
}

void MechanicCylinderBlockWithSwashPlate::initialize() {
    if (!(_J > 0.0)) fail("J must be positive, got {}", _J);
    // As Hopsan (getSafeMultiPortNodeDataPtr with a default value), the block clears the
    // pistons' nodes when it initializes, after the C-type pistons did: f, x, v, c, Zc and me
    // become 0. A piston's start position in the model reaches only the piston's own
    // initialize(); the strokes are centred on x = 0 (Hopsan's startX, read after the clearing).
    // Then the fixed equivalent piston mass, 0.02 kg.
    for (const auto& piston : _p1) {
        piston.f() = piston.x() = piston.v() = piston.c() = piston.Zc() = 0.0;
        piston.me() = 0.02;
    }
    const double t2 = _p2.T();
    _a2 = _p2.a();
    const double B = _B();
    const double numA[3] = {1.0, 0.0, 0.0};
    const double denA[3] = {0.0, B, _J};
    const double numW[2] = {1.0, 0.0};
    const double denW[2] = {B, _J};
    _filterA.initialize(_timestep, numA, denA, -t2, _a2);
    _filterW.initialize(_timestep, numW, denW, -t2, _p2.w());
    // Hopsan adds the pistons' inertia m_p (r_p^2/2 + r^2) to J only after the filters are set
    // up, so it never takes effect; koppla leaves J as given, for equal results.
}

// Piston i sits at a1 - offset - 2 pi i/n on the block (a1 = -a2); on a swash plate of angle
// `angle` at radius r it strokes x = r tan(angle) sin(.), so its force acts on the block with the
// lever r tan(angle) cos(.). The block: J w2' + (B + sum Zc_i l_i^2 + Zc2) w2 = sum c_i l_i - c2.
void MechanicCylinderBlockWithSwashPlate::step(double) {
    const double offset = _offset(), r = _r(), B = _B();
    const double c2 = _p2.c(), Zc2 = _p2.Zc();
    const double ta = std::tan(_angle());
    const double s = r * ta;
    const std::size_t n = _p1.size();
    const double spacing = 2.0 * std::numbers::pi / double(n);
    const double a1 = -_a2; // the previous step's angle, as Hopsan
    double cp = 0.0, Zp = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double lever = s * std::cos(a1 - offset - spacing * double(i));
        cp += _p1[i].c() * lever;
        Zp += _p1[i].Zc() * lever * lever;
    }
    const double damping = B + Zp + Zc2;
    const double denA[3] = {0.0, damping, _J};
    const double denW[2] = {damping, _J};
    _filterA.setDen(denA);
    _filterW.setDen(denW);
    _a2 = _filterA.update(cp - c2);
    const double w2 = _filterW.update(cp - c2);
    const double t2 = c2 + Zc2 * w2;
    const double w1 = -w2;
    for (std::size_t i = 0; i < n; ++i) {
        const double phase = a1 - offset - spacing * double(i);
        const MechanicNode& piston = _p1[i];
        piston.v() = s * std::cos(phase) * w1;
        piston.x() = s * std::sin(phase); // Hopsan's startX: 0 (see initialize())
        piston.f() = piston.c() + piston.Zc() * piston.v();
    }
    _torque.set(-t2);
    _movement.set(w1);
    _p2.T() = t2;
    _p2.a() = _a2;
    _p2.w() = w2;
}

} // namespace koppla::tlm
