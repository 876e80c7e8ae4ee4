#include "tlm/components/mechanic/MechanicVehicle1D.hpp"

#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

#include <cmath>

namespace koppla::tlm {

void MechanicVehicle1D::configure(Configurator& c) {
    c.description("1D vehicle driven through two wheel axles, with aerodynamic drag and rolling "
                  "resistance, Q-type (Hopsan's generated equations)");
    c.powerPort("Pmr1", _p1);
    c.powerPort("Pmr2", _p2);
    c.input("Mc", "Vehicle inertia at", "kg", 1000.0, _Mc);
    c.input("cfr", "C roll. resist.coeff.", "N/N", 0.02, _cfr);
    c.input("CdA", "effective front area", "m2", 0.5, _CdA);
    c.input("rwheel", "wheel radius", "m", 1.0, _rwheel);
    c.input("rho", "air density", "kg/m3", 1.25, _rho);
    c.output("vc", "Vehicle speed", "m/s", _vcOut);
    c.output("xc", "Vehicle position", "m", _xcOut);
    c.output("fd", "Aerodynamc drag", "N", _fdOut);
    c.output("fr", "Rolling resistance", "N", _frOut);
}

// Both are explicit (from the speed at the start of the step). The rolling resistance is a
// stiff damper Mc/dt limited to +-9.82 cfr Mc (Hopsan's g = 9.82).
void MechanicVehicle1D::resistances(double M) {
    _fd = _CdA() * _rho() * _vc * std::fabs(_vc) / 2.0;
    const double fc = 9.82 * _cfr() * M, Br = M / _timestep;
    _fre = limit(Br * _vc, -fc, fc);
}

void MechanicVehicle1D::updateDelayedParts(double M, double r) {
    const double dt = _timestep;
    _dV = (_fd * dt * r + _fre * dt * r - dt * _T1 - dt * _T2 - 2.0 * M * r * _vc) / (2.0 * M * r);
    _dX = (-(dt * _vc) - 2.0 * _xc) / 2.0;
    _dA = (-2.0 * r * _a1 - dt * _vc) / (2.0 * r);
}

void MechanicVehicle1D::initialize() {
    const double M = _Mc(), r = _rwheel();
    if (!(M > 0.0)) fail("Mc must be positive, got {}", M);
    if (r == 0.0) fail("rwheel must not be zero");
    _vc = _vcOut.get();
    _xc = _xcOut.get();
    _a1 = _p1.a();
    _T1 = _p1.T();
    _T2 = _p2.T();
    resistances(M);
    updateDelayedParts(M, r);
}

// Mc vc' = (T1 + T2)/rwheel - fd - fr by the trapezoid, xc' = vc, a1' = vc/rwheel, with the
// wheels' boundaries T_i = c_i - Zc_i vc/rwheel (w_i = -vc/rwheel): linear in the unknowns, so
// Hopsan's two Newton iterations give the trapezoid's answer after the first.
void MechanicVehicle1D::step(double) {
    const double M = _Mc(), r = _rwheel(), dt = _timestep;
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    resistances(M);
    std::array<double, 5> s{_vc, _xc, _a1, _T1, _T2};
    for (int iter = 1; iter <= 2; ++iter) {
        const double vc = s[0], xc = s[1], a1 = s[2], T1 = s[3], T2 = s[4];
        std::array<double, 5> F{
            (dt * (_fd * r + _fre * r - T1 - T2)) / (2.0 * M * r) + vc + _dV,
            -(dt * vc) / 2.0 + xc + _dX,
            a1 - (dt * vc) / (2.0 * r) + _dA,
            -c1 + T1 + (vc * Zc1) / r,
            -c2 + T2 + (vc * Zc2) / r,
        };
        NewtonMatrix<5> J{};
        J[0] = {1.0, 0.0, 0.0, -dt / (2.0 * M * r), -dt / (2.0 * M * r)};
        J[1] = {-dt / 2.0, 1.0, 0.0, 0.0, 0.0};
        J[2] = {-dt / (2.0 * r), 0.0, 1.0, 0.0, 0.0};
        J[3] = {Zc1 / r, 0.0, 0.0, 1.0, 0.0};
        J[4] = {Zc2 / r, 0.0, 0.0, 0.0, 1.0};
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
    }
    _vc = s[0];
    _xc = s[1];
    _a1 = s[2];
    _T1 = s[3];
    _T2 = s[4];
    updateDelayedParts(M, r);
    const double w = -(_vc / r), Je = M * (r * r);
    _p1.T() = _T1;
    _p1.a() = _a1;
    _p1.w() = w;
    _p1.Je() = Je;
    _p2.T() = _T2;
    _p2.a() = _a1;
    _p2.w() = w;
    _p2.Je() = Je;
    _vcOut.set(_vc);
    _xcOut.set(_xc);
    _fdOut.set(_fd);
    _frOut.set(_fre);
}

} // namespace koppla::tlm
