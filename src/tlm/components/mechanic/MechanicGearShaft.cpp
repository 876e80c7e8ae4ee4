#include "tlm/components/mechanic/MechanicGearShaft.hpp"

namespace koppla::tlm {

void MechanicGearShaft::configure(Configurator& c) {
    c.description("Torsion spring behind a gear (w1/w2 = gearRatio), C-type");
    c.powerPort("Pmr1", _p1);
    c.powerPort("Pmr2", _p2);
    c.input("gearRatio", "gear ratio wmr1/wmr2", "", 1.0, _gearRatio);
    c.input("Ks", "Spring constant (when applied at 2)", "Nm/rad", 1000.0, _Ks);
    c.input("alpha", "damping factor", "", 0.9, _alpha);
    // Hopsan also declares a constant "alpha" (0.3) whose value the input's overwrites at the
    // start: it is declared here too (models set both, "alpha" and "alpha#Value"), and not used.
    c.constant("alpha", "numerical damping (not used: the input alpha is)", "", 0.3,
               _alphaConstant);
}

// Hopsan's start state (a model starting with non-zero torques gets its quirks: c1 starts as
// g T1 - Z1 w1 and the filtered c1 as T1 / g).
void MechanicGearShaft::initialize() {
    _ks = _Ks();
    _a = _alpha();
    if (!(_a >= 0.0 && _a < 1.0)) fail("alpha must be in [0, 1), got {}", _a);
    const double g = _gearRatio();
    if (g == 0.0) fail("gearRatio must not be zero");
    const double Z2 = _ks * _timestep / (1.0 - _a);
    const double Z1 = _ks * _timestep / ((1.0 - _a) * (g * g));
    _c1 = g * _p1.T() - _p1.w() * Z1;
    _c2 = _p2.T() - _p2.w() * Z2;
    _c1f = _p1.T() / g;
    _c2f = _p2.T();
}

// With Z2 = Ks dt/(1 - alpha) and Z1 = Z2/g^2 (side 2's spring seen through the gear), the
// waves that cross are c1* = c2 + 2 Z2 w2 (reaching side 1 divided by g) and
// c2* = g (c1 + 2 Z1 w1), filtered with alpha; the filtered waves reach the nodes one step
// later (Hopsan's generated order), so T1 = T2 / g and the power T1 w1 = T2 w2 at rest.
void MechanicGearShaft::step(double) {
    const double g = _gearRatio(), a = _a, dt = _timestep;
    const double Z2 = _ks * dt / (1.0 - a), Z1 = _ks * dt / ((1.0 - a) * (g * g));
    const double c10 = _c2 + 2.0 * _p2.w() * Z2;
    const double c20 = _c1 * g + 2.0 * _ks * dt * _p1.w() / ((1.0 - a) * g);
    _c1 = _c1f / g;
    _c2 = _c2f;
    _c1f = (1.0 - a) * c10 + a * _c1f;
    _c2f = (1.0 - a) * c20 + a * _c2f;
    _p1.c() = _c1;
    _p1.Zc() = Z1;
    _p2.c() = _c2;
    _p2.Zc() = Z2;
}

} // namespace koppla::tlm
