#include "tlm/components/hydraulic/HydraulicPressureRelief2ValveG.hpp"

#include "tlm/components/hydraulic/GeneratedValveFunctions.hpp"
#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

#include <cmath>

namespace koppla::tlm {

using compgen::dxSignedSquareL;
using compgen::lowLimit;
using compgen::signedSquareL;

void HydraulicPressureRelief2ValveG::configure(Configurator& c) {
    c.description("Pressure relief valve with a spool mass (Hopsan's generated equations), "
                  "Q-type");
    c.powerPort("P1", _p1);
    c.powerPort("P2", _p2);
    c.input("pref", "Reference pressure", "Pa", 1e7, _pref);
    c.input("rho", "Oil density", "kg/m3", 870.0, _rhoIn);
    c.input("visc", "viscosity ", "Ns/m2", 0.03, _viscIn);
    c.input("Dv", "Spool diameter", "m", 0.01, _DvIn);
    c.input("Bv", "Damping", "N/(m s)", 1000.0, _BvIn);
    c.input("Mv", "Spool mass", "kg", 0.03, _MvIn);
    c.input("Xvmax", "Max spool displacement", "m", 0.03, _XvmaxIn);
    c.input("Cq", "Flow coefficient", "", 0.67, _CqIn);
    c.input("phi", "Stream angle", "rad", 1.17, _phiIn);
    c.input("ks", "Spring constant", "N/m", 10000.0, _ksIn);
    c.input("p0", "Turbulent pressure trans.", "Pa", 100000.0, _p0In);
    c.output("xv", "Spool position", "m", _xvOut, 0.0);
    c.output("dxv", "Spool velocity", "m/s", _dxvOut, 0.0);
}

// Mv xv'' + Bv xv' + ke xv = Av (p1 - p2 - pref), both integrators trapezoidal.
HydraulicPressureRelief2ValveG::Parts
HydraulicPressureRelief2ValveG::delayedParts(double ke) const {
    const double dt = _timestep, dt2 = dt * dt, pref = _pref();
    const double den = 2.0 * _Bv * dt + ke * dt2 + 4.0 * _Mv;
    const double load =
        -_Av * dt2 * _pr1 + _Av * dt2 * _pr2 + _Av * dt2 * pref; // Av dt^2 (pref - dp)
    return {
        (2.0 * load + 2.0 * ke * dt2 * _xv - 8.0 * _Mv * _xv) / den,
        (load - 2.0 * _Bv * dt * _xv + ke * dt2 * _xv + 4.0 * _Mv * _xv) / den,
        (_Bv * _dxv * dt - 2.0 * _dxv * _Mv - _Av * dt * _pr1 + _Av * dt * _pr2 + _Av * dt * pref +
         ke * dt * _xv) /
            (_Bv * dt + 2.0 * _Mv),
    };
}

void HydraulicPressureRelief2ValveG::initialize() {
    _rho = _rhoIn();
    _Bv = _BvIn();
    _Mv = _MvIn();
    _Xvmax = _XvmaxIn();
    _Cq = _CqIn();
    _phi = _phiIn();
    _ks = _ksIn();
    _p0 = _p0In();
    if (!(_rho > 0.0)) fail("rho must be positive, got {}", _rho);
    // Hopsan's generated code rounds pi: 0.785398 Dv^2 and 3.14159 Dv (no opening fraction).
    _Av = 0.785398 * _DvIn() * _DvIn();
    _w = 3.14159 * _DvIn() * std::sin(_phi);
    _pr1 = _p1.p();
    _pr2 = _p2.p();
    _q2 = _p2.q();
    _xv = _xvOut.get();
    _dxv = _dxvOut.get();
    const Parts d = delayedParts(2.0 * _Cq * (_pr1 - _pr2) * _w * std::cos(_phi) + _ks);
    _d11 = d.d11;
    _d12 = _d12Newest = d.d12;
    _d21 = d.d21;
}

// Unknowns xv, dxv, q2, p1, p2; two damped Newton iterations from the previous step's solution,
// with ke = ks + 2 Cq (p1 - p2) w cos(phi) of the previous step:
//   xv  = limit(Av dt^2 (p1 - p2 - pref)/den - d11 - d12, 0, Xvmax),  den = 2 Bv dt + ke dt^2 + 4
//   Mv dxv = dxLimit(that limited value) (dt (Av (p1 - p2 - pref) - ke xv)/(Bv dt + 2 Mv) - d21) q2
//   = Cq w xv sqrt(2/rho) signedSquareL(p1 - p2, p0),  p1 = max(c1 - Zc1 q2, 0), p2  = max(c2 + Zc2
//   q2, 0)
void HydraulicPressureRelief2ValveG::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double pref = _pref(), dt = _timestep, dt2 = dt * dt;
    const double ke = 2.0 * _Cq * (_pr1 - _pr2) * _w * std::cos(_phi) + _ks;
    const double den = 2.0 * _Bv * dt + ke * dt2 + 4.0 * _Mv, denV = _Bv * dt + 2.0 * _Mv;
    const double kq = 1.4142135623730951 * _Cq * std::sqrt(1.0 / _rho) * _w;
    std::array<double, 5> s{_xv, _dxv, _q2, _pr1, _pr2};
    for (int iter = 1; iter <= 2; ++iter) {
        const double xv = s[0], dxv = s[1], q2 = s[2], p1 = s[3], p2 = s[4];
        const double xs = -((_Av * dt2 * (-p1 + p2 + pref)) / den) - _d11 - _d12;
        const double dxs = dxLimit(xs, 0.0, _Xvmax);
        const double dxl = dxLimit(limit(xs, 0.0, _Xvmax), 0.0, _Xvmax);
        const double ssl = signedSquareL(p1 - p2, _p0), dssl = dxSignedSquareL(p1 - p2, _p0);
        std::array<double, 5> F{
            xv - limit(xs, 0.0, _Xvmax),
            dxv - dxl * (-((dt * (_Av * (-p1 + p2 + pref) + ke * xv)) / denV) - _d21),
            q2 - kq * xv * ssl,
            p1 - lowLimit(c1 - q2 * Zc1, 0.0),
            p2 - lowLimit(c2 + q2 * Zc2, 0.0),
        };
        NewtonMatrix<5> J{};
        J[0] = {1.0, 0.0, 0.0, -(_Av * dt2 * dxs) / den, (_Av * dt2 * dxs) / den};
        J[1] = {(ke * dt * dxl) / denV, 1.0, 0.0, -(_Av * dt * dxl) / denV,
                (_Av * dt * dxl) / denV};
        J[2] = {-kq * ssl, 0.0, 1.0, -kq * xv * dssl, kq * xv * dssl};
        J[3] = {0.0, 0.0, Zc1 * dxLowLimit(c1 - q2 * Zc1, 0.0), 1.0, 0.0};
        J[4] = {0.0, 0.0, -(Zc2 * dxLowLimit(c2 + q2 * Zc2, 0.0)), 0.0, 1.0};
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
    }
    _xv = s[0];
    _dxv = s[1];
    _q2 = s[2];
    _pr1 = s[3];
    _pr2 = s[4];
    const Parts d = delayedParts(ke);
    _d11 = d.d11;
    _d12 = _d12Newest; // the position's second part reaches two steps back
    _d12Newest = d.d12;
    _d21 = d.d21;
    _p1.p() = _pr1;
    _p1.q() = -_q2;
    _p2.p() = _pr2;
    _p2.q() = _q2;
    _xvOut.set(_xv);
    _dxvOut.set(_dxv);
}

} // namespace koppla::tlm
