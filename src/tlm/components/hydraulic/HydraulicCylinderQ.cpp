#include "tlm/components/hydraulic/HydraulicCylinderQ.hpp"

namespace koppla::tlm {

void HydraulicCylinderQ::configure(Configurator& c) {
    c.description("Hydraulic cylinder of Q-type with mass load");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.powerPort("P3", _p3);
    c.input("A_1", "Piston Area 1", "m^2", 0.0001, _A1);
    c.input("A_2", "Piston Area 2", "m^2", 0.0001, _A2);
    c.input("B_p", "Viscous Friction Coefficient of Piston", "Ns/m", 0.0, _Bp);
    c.input("B_l", "Viscous Friction of Load", "Ns/m", 0.0, _Bl);
    c.input("k_l", "Stiffness of Load", "N/m", 100.0, _kl);
    c.constant("m_l", "Inertia Load", "kg", 0.05, _mass);
    c.constant("s_l", "Stroke", "m", 0.01, _stroke);
}

void HydraulicCylinderQ::initialize() {
    if (_mass <= 0.0) fail("m_l must be positive, got {}", _mass);
    if (_stroke < 0.0) fail("s_l must not be negative, got {}", _stroke);
    const double B = _Bl() + _Bp();
    // x3 = F / (m s^2 + B s + k_l) on [0, s_l];  v3 = (F - k_l x3) / (m s + B).
    const double posNum[3] = {1.0, 0.0, 0.0};
    _posDen[0] = _kl();
    _posDen[1] = B;
    _posDen[2] = _mass;
    const double velNum[2] = {1.0, 0.0};
    _velDen[0] = B;
    _velDen[1] = _mass;
    _position.initialize(_timestep, posNum, _posDen, 0.0, _p3.x(), 0.0, _stroke);
    _velocity.initialize(_timestep, velNum, _velDen, 0.0, _p3.v());
}

void HydraulicCylinderQ::step(double) {
    double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double cx3 = _p3.c(), Zx3 = _p3.Zc();
    const double A1 = _A1(), A2 = _A2(), B = _Bl() + _Bp(), kl = _kl();

    double p1 = 0.0, q1 = 0.0, p2 = 0.0, q2 = 0.0, x3 = 0.0, v3 = 0.0;
    bool cav1 = false, cav2 = false;
    // A cavitating chamber is held at p = 0 (c = Zc = 0) and the step is taken again from the
    // saved filter states. As in Hopsan, chamber 2 marks chamber 1 as handled (cav2 stays false),
    // which at most adds one more pass; results are kept identical.
    for (;;) {
        const SecondOrderTransferFunction position = _position;
        const FirstOrderTransferFunction velocity = _velocity;
        // The hydraulic side seen along the piston axis: force wave and mechanical impedance.
        const double cx1 = A1 * c1 - A2 * c2;
        const double Zx1 = A1 * A1 * Zc1 + A2 * A2 * Zc2;
        _posDen[1] = B + Zx1 + Zx3;
        _position.setDen(_posDen);
        x3 = _position.update(cx1 - cx3);
        if (_position.isSaturated()) {
            // At an end stop the piston stands still.
            _velocity.initializeValues(0.0, 0.0);
            v3 = 0.0;
        } else {
            _velDen[0] = B + Zx1 + Zx3;
            _velocity.setDen(_velDen);
            v3 = _velocity.update(cx1 - cx3 - kl * x3);
        }
        q1 = -A1 * v3;
        q2 = A2 * v3;
        p1 = c1 + Zc1 * q1;
        p2 = c2 + Zc2 * q2;

        bool again = false;
        if (p1 < 0.0) {
            p1 = c1 = Zc1 = 0.0;
            if (!cav1) cav1 = again = true;
        }
        if (p2 < 0.0) {
            p2 = c2 = Zc2 = 0.0;
            if (!cav2) cav1 = again = true;
        }
        if (!again) break;
        _position = position;
        _velocity = velocity;
    }

    _p1.p() = p1;
    _p1.q() = q1;
    _p2.p() = p2;
    _p2.q() = q2;
    _p3.f() = cx3 + Zx3 * v3;
    _p3.x() = x3;
    _p3.v() = v3;
}

} // namespace koppla::tlm
