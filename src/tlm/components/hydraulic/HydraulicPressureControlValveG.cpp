#include "tlm/components/hydraulic/HydraulicPressureControlValveG.hpp"

#include "tlm/components/hydraulic/GeneratedValveFunctions.hpp"
#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

#include <cmath>

namespace koppla::tlm {

using compgen::dxAbs;
using compgen::dxSignedSquareL;
using compgen::lowLimit;
using compgen::signedSquareL;

void HydraulicPressureControlValveG::configure(Configurator& c) {
    c.description(
        "Pressure control valve with spool dynamics (Hopsan's generated equations), Q-type");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.powerPort("P3", _p3, "Opening pilot (no flow)");
    c.powerPort("P4", _p4, "Closing pilot (no flow)");
    c.input("pref", "Reference pressure", "Pa", 1e6, _pref);
    c.input("rho", "Oil density", "kg/m3", 870.0, _rhoIn);
    c.input("visc", "viscosity ", "Ns/m2", 0.03, _viscIn);
    c.input("Dv", "Spool diameter", "m", 0.01, _DvIn);
    c.input("frac", "Fraction of spool opening", "", 0.1, _fracIn);
    c.input("Bv", "Damping", "N/(m s)", 1000.0, _BvIn);
    c.input("Xvmax", "Max spool displacement", "m", 0.002, _XvmaxIn);
    c.input("Cq", "Flow coefficient", "", 0.67, _CqIn);
    c.input("phi", "Stream angle", "rad", 1.17, _phiIn);
    c.input("ks", "Spring constant", "N/m", 10000.0, _ksIn);
    c.input("p0", "Turbulent pressure trans.", "Pa", 100000.0, _p0In);
    c.output("xv", "Spool position", "m", _xvOut, 0.0);
}

// The part of the spool's trapezoidal integrator that the next step takes from this one:
// Bv xv' + ke xv = Av G with G = p3 - p4 - pref and ke = ks + 2 Cq |p1 - p2| w cos(phi).
double HydraulicPressureControlValveG::delayedPart() const {
    const double dt = _timestep;
    const double keDt = _ks * dt + 2.0 * _Cq * dt * _w * std::fabs(_pr1 - _pr2) * std::cos(_phi);
    return (-(_Av * dt * (_pr3 - _pr4 - _pref())) - 2.0 * _Bv * _xv + keDt * _xv) /
           (2.0 * _Bv + keDt);
}

void HydraulicPressureControlValveG::initialize() {
    _rho = _rhoIn();
    _Bv = _BvIn();
    _Xvmax = _XvmaxIn();
    _Cq = _CqIn();
    _phi = _phiIn();
    _ks = _ksIn();
    _p0 = _p0In();
    if (!(_rho > 0.0)) fail("rho must be positive, got {}", _rho);
    // Hopsan's generated code rounds pi: 0.785398 Dv^2 and 3.14159 Dv.
    _Av = 0.785398 * _DvIn() * _DvIn();
    _w = 3.14159 * _DvIn() * _fracIn() * std::sin(_phi);
    _pr1 = _p1.p();
    _pr2 = _p2.p();
    _pr3 = _p3.c();
    _pr4 = _p4.c();
    _q2 = _p2.q();
    _xv = _xvOut.get();
    _delayed = delayedPart();
}

// Unknowns xv, q2, p1, p2 (the pilots p = c, no flow); two damped Newton iterations from the
// previous step's solution:
//   xv = limit(Av dt G/D - delayed, 0, Xvmax),  G = p3 - p4 - pref,
//        D = 2 Bv + ks dt + 2 Cq dt |p1 - p2| w cos(phi)
//   q2 = Cq w xv sqrt(2/rho) signedSquareL(p1 - p2, p0)
//   p1 = max(c1 - Zc1 q2 [p1 > 0], 0),  p2 = max(c2 + Zc2 q2 [p2 > 0], 0)
void HydraulicPressureControlValveG::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double p3 = _p3.c(), p4 = _p4.c();
    _pr3 = p3;
    _pr4 = p4;
    const double pref = _pref(), dt = _timestep;
    const double kq = 1.4142135623730951 * _Cq * std::sqrt(1.0 / _rho) * _w;
    const double kf = 2.0 * _Cq * dt * _w * std::cos(_phi); // d D / d|p1 - p2|
    std::array<double, 4> s{_xv, _q2, _pr1, _pr2};
    for (int iter = 1; iter <= 2; ++iter) {
        const double xv = s[0], q2 = s[1], p1 = s[2], p2 = s[3];
        const double D = 2.0 * _Bv + _ks * dt + kf * std::fabs(p1 - p2);
        const double G = p3 - p4 - pref;
        const double xs = (_Av * dt * G) / D - _delayed;
        const double dxs = dxLimit(xs, 0.0, _Xvmax);
        const double dD1 = kf * dxAbs(p1 - p2); // d D / d p1 = - d D / d p2
        const double dxs1 = _Av * dt * (0.0 / D - G * dD1 / (D * D));
        const double dxs2 = _Av * dt * (0.0 / D + G * dD1 / (D * D));
        const double ssl = signedSquareL(p1 - p2, _p0), dssl = dxSignedSquareL(p1 - p2, _p0);
        const double on1 = onPositive(p1), on2 = onPositive(p2);
        const double a1 = c1 - q2 * Zc1 * on1, a2 = c2 + q2 * Zc2 * on2;
        std::array<double, 4> F{
            xv - limit(xs, 0.0, _Xvmax),
            q2 - kq * xv * ssl,
            p1 - lowLimit(a1, 0.0),
            p2 - lowLimit(a2, 0.0),
        };
        NewtonMatrix<4> J{};
        J[0] = {1.0, 0.0, -dxs1 * dxs, -dxs2 * dxs};
        J[1] = {-kq * ssl, 1.0, -kq * xv * dssl, kq * xv * dssl};
        J[2] = {0.0, Zc1 * dxLowLimit(a1, 0.0) * on1, 1.0, 0.0};
        J[3] = {0.0, -(Zc2 * dxLowLimit(a2, 0.0) * on2), 0.0, 1.0};
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
    }
    _xv = s[0];
    _q2 = s[1];
    _pr1 = s[2];
    _pr2 = s[3];
    _delayed = delayedPart();
    _p1.p() = _pr1;
    _p1.q() = -_q2;
    _p2.p() = _pr2;
    _p2.q() = _q2;
    _p3.p() = _pr3;
    _p3.q() = 0.0;
    _p4.p() = _pr4;
    _p4.q() = 0.0;
    _xvOut.set(_xv);
}

} // namespace koppla::tlm
