#include "tlm/components/mechanic/MechanicFreeLengthWall.hpp"

namespace koppla::tlm {

namespace {
constexpr double kNum[2] = {1.0, 0.0};
} // namespace

void MechanicFreeLengthWall::configure(Configurator& c) {
    c.description("Wall with free length: free motion until the stop position, then a dead stop");
    c.powerPort("Pm1", _pm1);
    c.input("B", "Viscous Friction", "Ns/m", 0.001, _B);
    c.constant("m_e", "Equivalent Mass", "kg", 1.0, _me);
    c.constant("stop_pos", "The position of the stop", "m", 0.0, _stopPos);
}

void MechanicFreeLengthWall::initialize() {
    const double B = _B();
    if (B < 0.0) fail("B must not be negative, got {}", B);
    // Free motion is v = -c / (B + Zc): without damping and impedance it has no finite speed.
    if (B + _pm1.Zc() <= 0.0)
        fail("B + Zc must be positive (B = {}, Zc = {}); with B = 0 connect a compliant "
             "component such as a spring",
             B, _pm1.Zc());
    const double denX[2] = {0.0, B};
    const double denV[2] = {B, 0.0};
    _filterX.initialize(_timestep, kNum, denX, -_pm1.c(), _pm1.x());
    _filterV.initialize(_timestep, kNum, denV, -_pm1.c(), _pm1.v());
    _pm1.me() = _me;
}

void MechanicFreeLengthWall::step(double) {
    const double c = _pm1.c(), Zc = _pm1.Zc();
    const double damping = _B() + Zc;
    const double denX[2] = {0.0, damping};
    const double denV[2] = {damping, 0.0};
    _filterX.setDen(denX);
    _filterV.setDen(denV);

    double x = _filterX.update(-c);
    double v = _filterV.update(-c);
    double f = 0.0; // free: nothing to push against
    // Positions count positive out of the port, so x <= stop_pos means the port has reached the
    // wall: it stops at once (inelastic) and the filters restart from the wall.
    if (x <= _stopPos) {
        x = _stopPos;
        v = 0.0;
        _filterX.initializeValues(-c, x);
        _filterV.initializeValues(-c, v);
        f = c + Zc * v;
    }
    _pm1.f() = f;
    _pm1.x() = x;
    _pm1.v() = v;
}

} // namespace koppla::tlm
