#include "tlm/components/hydraulic/HydraulicMotorJload.hpp"

#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

#include <algorithm>

namespace koppla::tlm {

void HydraulicMotorJload::configure(Configurator& c) {
    c.description("Hydraulic motor with load inertia, Q-type (Hopsan's generated equations)");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.powerPort("Pm1", _pm);
    c.input("Dm", "Displacement", "m3", 0.000049999999999999996, _Dm);
    c.input("Cim", "Leak coeff.", "m3/(s Pa)", 0.0, _Cim);
    c.input("Bm", "Visc. friction coeff.", "N/m/s", 0.0, _Bm); // Hopsan's unit string (N m s/rad)
    c.input("Jm", "Moment of inertia", "kg", 0.1, _Jm);        // (kg m^2)
}

// The parts of the trapezoidal integrals of J w' + B w = D (p1 - p2) - T, theta' = w that the
// next steps take from this one (D = Dm/(2 pi), Hopsan's 0.159155).
void HydraulicMotorJload::updateDelayed() {
    const double dt = _timestep, dt2 = dt * dt, D = 0.159155 * _D, J = _J, B = _B;
    const double denX = 4.0 * J + 2.0 * B * dt;
    _d11 = (-0.31831 * _D * dt2 * _pr1 + 0.31831 * _D * dt2 * _pr2 - 8.0 * J * _theta +
            2.0 * dt2 * _T) /
           denX;
    _d12Newest =
        (-D * dt2 * _pr1 + D * dt2 * _pr2 + 4.0 * J * _theta - 2.0 * B * dt * _theta + dt2 * _T) /
        denX;
    _d21 = (-D * dt * _pr1 + D * dt * _pr2 + dt * _T - 2.0 * J * _w + B * dt * _w) /
           (2.0 * J + B * dt);
}

void HydraulicMotorJload::initialize() {
    _D = _Dm();
    _Ci = _Cim();
    _B = _Bm();
    _J = _Jm();
    if (!(_J > 0.0)) fail("Jm must be positive, got {}", _J);
    _pr1 = _p1.p();
    _pr2 = _p2.p();
    _q2 = _p2.q();
    _T = _pm.T();
    _theta = _pm.a();
    _w = _pm.w();
    _Je = _pm.Je();
    updateDelayed();
    _d12 = _d12Newest;
}

// J w' + B w = D (p1 - p2) - T, theta' = w (trapezoidal), q2 = D w + Cim (p1 - p2), q1 = -q2,
// p1 = max(c1 - Zc1 q2, 0), p2 = max(c2 + Zc2 q2, 0), T = c_m + Zc_m w. Two damped Newton
// iterations from the previous step's solution (Hopsan's generated code).
void HydraulicMotorJload::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double cm = _pm.c(), Zcm = _pm.Zc(), dt = _timestep, dt2 = dt * dt;
    const double D = 0.159155 * _D, Ci = _Ci;
    const double denX = 4.0 * _J + 2.0 * _B * dt, denV = 2.0 * _J + _B * dt;
    std::array<double, 6> s{_theta, _w, _q2, _pr1, _pr2, _T};
    for (int iter = 1; iter <= 2; ++iter) {
        const double theta = s[0], w = s[1], q2 = s[2], p1 = s[3], p2 = s[4], T = s[5];
        const double load = -D * p1 + D * p2 + T;
        const double port1 = c1 - q2 * Zc1, port2 = c2 + q2 * Zc2;
        std::array<double, 6> F{
            theta + dt2 * load / denX + _d11 + _d12,
            dt * load / denV + w + _d21,
            Ci * (-p1 + p2) + q2 - D * w,
            p1 - std::max(port1, 0.0),
            p2 - std::max(port2, 0.0),
            -cm + T - w * Zcm,
        };
        NewtonMatrix<6> J{};
        J[0] = {1.0, 0.0, 0.0, -D * dt2 / denX, D * dt2 / denX, dt2 / denX};
        J[1] = {0.0, 1.0, 0.0, -D * dt / denV, D * dt / denV, dt / denV};
        J[2] = {0.0, -D, 1.0, -Ci, Ci, 0.0};
        J[3] = {0.0, 0.0, Zc1 * dxLowLimit(port1, 0.0), 1.0, 0.0, 0.0};
        J[4] = {0.0, 0.0, -(Zc2 * dxLowLimit(port2, 0.0)), 0.0, 1.0, 0.0};
        J[5] = {0.0, -Zcm, 0.0, 0.0, 0.0, 1.0};
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
    }
    _theta = s[0];
    _w = s[1];
    _q2 = s[2];
    _pr1 = s[3];
    _pr2 = s[4];
    _T = s[5];
    _d12 = _d12Newest; // the angle integrator reaches two steps back
    updateDelayed();
    _p1.p() = _pr1;
    _p1.q() = -_q2;
    _p2.p() = _pr2;
    _p2.q() = _q2;
    _pm.T() = _T;
    _pm.a() = _theta;
    _pm.w() = _w;
    _pm.Je() = _Je; // as Hopsan: the start value, written back every step
}

} // namespace koppla::tlm
