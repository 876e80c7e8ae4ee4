#include "tlm/components/hydraulic/HydraulicPiston.hpp"

#include "tlm/numerics/Hydraulics.hpp"

namespace koppla::tlm {

void HydraulicPiston::configure(Configurator& c) {
    c.description("Hydraulic piston of C-type: two chambers as TLM lines to the piston");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.powerPort("Pm1", _pm);
    c.input("A1", "Piston area 1", "m2", 0.001, _A1);
    c.input("A2", "Piston area 2", "m2", 0.001, _A2);
    c.input("V01", "Dead Volume Piston 1", "m3", 0.001, _V01);
    c.input("V02", "Dead Volume Piston 2", "m3", 0.001, _V02);
    c.input("SL", "Stroke", "m", 0.5, _SL);
    c.input("betae", "Bulk modulus", "Pa", 1.7e7, _betae);
    c.input("alpha", "Damp. factor", "1/s ", 0.0, _alpha);
}

// Every wave starts at its port's start pressure; one step is taken here (as Hopsan).
void HydraulicPiston::initialize() {
    if (!(_betae() > 0.0)) fail("betae must be positive, got {}", _betae());
    if (!(_alpha() < 1.0)) fail("alpha must be below 1, got {}", _alpha());
    _c1 = _cp1 = _p1.p();
    _c2 = _cp2 = _p2.p();
    step(_startTime);
}

// V1 = V01 + A1 limit(-x, 0, SL), V2 = V02 + A2 limit(SL + x, 0, SL), Zc = betae dt/((1 - alpha) V)
// (this step's volume). Each chamber is a line between its port (c, q) and the piston (cp, qp):
// qp1 = A1 v, qp2 = -A2 v, c <- (1 - alpha)(cp + 2 Zc qp) + alpha c,
// cp <- (1 - alpha)(c + 2 Zc q) + alpha cp (both from the old waves); the rod sees
// c_m = A1 cp1 - A2 cp2, Zc_m = A1^2 Zc1 + A2^2 Zc2 (no friction, no end stops).
void HydraulicPiston::step(double) {
    const double A1 = _A1(), A2 = _A2(), SL = _SL(), betae = _betae(), alpha = _alpha();
    const double x = _pm.x(), v = _pm.v(), dt = _timestep;
    const double V1 = _V01() + A1 * limit(-x, 0.0, SL);
    const double V2 = _V02() + A2 * limit(SL + x, 0.0, SL);
    const double Zc1 = (betae * dt) / ((1.0 - alpha) * V1);
    const double Zc2 = (betae * dt) / ((1.0 - alpha) * V2);
    const double qp1 = A1 * v, qp2 = -(A2 * v);
    const double c10 = _cp1 + 2.0 * qp1 * Zc1, c20 = _cp2 + 2.0 * qp2 * Zc2;
    const double cp10 = _c1 + 2.0 * _p1.q() * Zc1, cp20 = _c2 + 2.0 * _p2.q() * Zc2;
    _c1 = (1.0 - alpha) * c10 + alpha * _c1;
    _cp1 = (1.0 - alpha) * cp10 + alpha * _cp1;
    _c2 = (1.0 - alpha) * c20 + alpha * _c2;
    _cp2 = (1.0 - alpha) * cp20 + alpha * _cp2;
    _p1.c() = _c1;
    _p1.Zc() = Zc1;
    _p2.c() = _c2;
    _p2.Zc() = Zc2;
    _pm.c() = A1 * _cp1 - A2 * _cp2;
    _pm.Zc() = A1 * A1 * Zc1 + A2 * A2 * Zc2;
}

} // namespace koppla::tlm
