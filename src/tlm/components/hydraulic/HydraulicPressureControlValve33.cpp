#include "tlm/components/hydraulic/HydraulicPressureControlValve33.hpp"

#include "tlm/components/hydraulic/GeneratedValveFunctions.hpp"
#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

#include <cmath>

namespace koppla::tlm {

using compgen::dxAbs;
using compgen::dxSignedSquareL;
using compgen::limitEither;
using compgen::lowLimit;
using compgen::signedSquareL;

void HydraulicPressureControlValve33::configure(Configurator& c) {
    c.description("Pressure controlled 3/3 valve with first-order spool dynamics (Hopsan's "
                  "generated equations), Q-type");
    c.powerPort("P1", _p1, "Supply");
    c.powerPort("P2", _p2, "Tank");
    c.powerPort("P3", _p3, "Controlled port");
    c.powerPort("P4", _p4, "Pilot (no flow)");
    c.input("pref", "Reference pressure", "Pa", 1e6, _pref);
    c.input("rho", "Oil density", "kg/m3", 870.0, _rhoIn);
    c.input("Cq", "Flow coefficient.", "", 0.67, _CqIn);
    c.input("Sd", "spool diameter", "m", 0.01, _SdIn);
    c.input("Frap", "Spool cricle fraction(P-A)", "", 1.0, _FrapIn);
    c.input("Frat", "Spool cricle fraction(A-T)", "", 1.0, _FratIn);
    c.input("Xap0", "Underlap", "m", 0.0, _Xap0In);
    c.input("Xat0", "Underlap", "m", 0.0, _Xat0In);
    c.input("plam", "Turbulence onset pressure", "Pa", 10000.0, _plamIn);
    c.input("Bv", "Damping", "N/(m s)", 100.0, _BvIn);
    c.input("Xvmin", "Max spool displacement", "m", -0.01, _XvminIn);
    c.input("Xvmax", "Max spool displacement", "m", 0.01, _XvmaxIn);
    c.input("phi", "Stream angle", "rad", 0.03, _phiIn);
    c.input("ks", "Spring constant", "N/m", 100.0, _ksIn);
    c.output("xv", "Spool position", "m", _xvOut, 0.0);
}

// The spool balance Bv xv' + (ks + kf) xv = Av (p4 - pref) in trapezoidal form has the
// denominator 2 Bv + dt (ks + kf); the flow-force stiffness kf = 2 pi Cq Sd cos(phi) (Frap |p1 -
// p3| + Frat |p2 - p3|) counts an edge only while it is open (Hopsan's 6.28319).
HydraulicPressureControlValve33::Balance
HydraulicPressureControlValve33::balance(double xv, double p1, double p2, double p3) const {
    const double dt = _timestep, k = 6.28319 * _Cq * dt * _Sd * std::cos(_phi);
    const double openPA = onPositive(limitEither(_Xap0 + xv, 0.0, _Xap0 + _Xvmax));
    const double openTA = onPositive(limitEither(-_Xat0 - xv, 0.0, -_Xat0 - _Xvmin));
    const double kPA = k * _Frap * openPA, kTA = k * _Frat * openTA;
    const double den = 2.0 * _Bv + _ks * dt + kTA * std::fabs(p2 - p3) + kPA * std::fabs(p1 - p3);
    const double d1 = kPA * dxAbs(p1 - p3), d2 = kTA * dxAbs(p2 - p3);
    return {den, d1, d2, -d1 - d2};
}

double HydraulicPressureControlValve33::delayedPart(double p4) const {
    const double dt = _timestep;
    const Balance b = balance(_xv, _pr1, _pr2, _pr3);
    // (den - 2 Bv) xv is the spring and flow-force part of the numerator.
    return (-1.0 * _Av * dt * p4 + _Av * dt * _pref() - 2.0 * _Bv * _xv +
            (b.den - 2.0 * _Bv) * _xv) /
           b.den;
}

void HydraulicPressureControlValve33::initialize() {
    if (!(_rhoIn() > 0.0)) fail("rho must be positive, got {}", _rhoIn());
    _Cq = _CqIn();
    _Sd = _SdIn();
    _Frap = _FrapIn();
    _Frat = _FratIn();
    _Xap0 = _Xap0In();
    _Xat0 = _Xat0In();
    _plam = _plamIn();
    _Bv = _BvIn();
    _Xvmin = _XvminIn();
    _Xvmax = _XvmaxIn();
    _phi = _phiIn();
    _ks = _ksIn();
    _Ks = 1.4142135623730951 * _Cq / std::sqrt(_rhoIn());
    _Av = 0.785398 * _Sd * _Sd; // pi/4 rounded as the generated code has it
    _xv = _xvOut.get();
    _q1 = _p1.q();
    _q2 = _p2.q();
    _q3 = _p3.q();
    _q4 = _p4.q();
    _pr1 = _p1.p();
    _pr2 = _p2.p();
    _pr3 = _p3.p();
    _delayed = delayedPart(_p4.c());
}

// Unknowns xv, q1, q2, q3, p1, p2, p3 (p4 = c4); two damped Newton iterations from the previous
// step's solution:
//   xv = limit(Av dt (p4 - pref)/den - delayed, Xvmin, Xvmax)
//   q1 = -K_PA sSL(p1 - p3),  q2 = -K_TA sSL(p2 - p3),  q3 = K_PA sSL(p1 - p3) + K_TA sSL(p2 - p3)
//   K_PA = pi Frap Ks Sd limit(Xap0 + xv, 0, Xap0 + Xvmax),
//   K_TA = pi Frat Ks Sd limit(Xap0 - xv, 0, Xat0 + Xvmax)   (Hopsan's Xap0 in the T edge)
//   p_i = max(c_i + Zc_i q_i [p_i > 0], 0)
void HydraulicPressureControlValve33::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double c3 = _p3.c(), Zc3 = _p3.Zc(), p4 = _p4.c();
    const double pref = _pref(), dt = _timestep;
    const double kPA = 3.14159 * _Frap * _Ks * _Sd, kTA = 3.14159 * _Frat * _Ks * _Sd;
    std::array<double, 7> s{_xv, _q1, _q2, _q3, _pr1, _pr2, _pr3};
    for (int iter = 1; iter <= 2; ++iter) {
        const double xv = s[0], q1 = s[1], q2 = s[2], q3 = s[3], p1 = s[4], p2 = s[5], p3 = s[6];
        const Balance b = balance(xv, p1, p2, p3);
        const double force = _Av * dt * (pref - p4);
        const double xs = -(force / b.den) - _delayed;
        const double dxs = dxLimit(xs, _Xvmin, _Xvmax);
        const double xPA = limitEither(_Xap0 + xv, 0.0, _Xap0 + _Xvmax);
        const double xTA = limitEither(_Xap0 - xv, 0.0, _Xat0 + _Xvmax);
        const double dxPA = dxLimit(_Xap0 + xv, 0.0, _Xap0 + _Xvmax);
        const double dxTA = dxLimit(_Xap0 - xv, 0.0, _Xat0 + _Xvmax);
        const double s13 = signedSquareL(p1 - p3, _plam), ds13 = dxSignedSquareL(p1 - p3, _plam);
        const double s23 = signedSquareL(p2 - p3, _plam), ds23 = dxSignedSquareL(p2 - p3, _plam);
        const double on1 = onPositive(p1), on2 = onPositive(p2), on3 = onPositive(p3);
        const double a1 = c1 + q1 * Zc1 * on1, a2 = c2 + q2 * Zc2 * on2, a3 = c3 + q3 * Zc3 * on3;
        std::array<double, 7> F{
            xv - limitEither(xs, _Xvmin, _Xvmax),
            q1 + kPA * xPA * s13,
            q2 + kTA * xTA * s23,
            q3 - kPA * xPA * s13 - kTA * xTA * s23,
            p1 - lowLimit(a1, 0.0),
            p2 - lowLimit(a2, 0.0),
            p3 - lowLimit(a3, 0.0),
        };
        // d xs / d p_k = force dDen_k / den^2 (the switching of the flow-force terms is not
        // differentiated, as in Hopsan).
        const double g = -force * dxs / (b.den * b.den);
        NewtonMatrix<7> J{};
        J[0] = {1.0, 0.0, 0.0, 0.0, g * b.dDen1, g * b.dDen2, g * b.dDen3};
        J[1] = {kPA * dxPA * s13, 1.0, 0.0, 0.0, kPA * ds13 * xPA, 0.0, -kPA * ds13 * xPA};
        J[2] = {-kTA * dxTA * s23, 0.0, 1.0, 0.0, 0.0, kTA * ds23 * xTA, -kTA * ds23 * xTA};
        J[3] = {-kPA * dxPA * s13 + kTA * dxTA * s23,
                0.0,
                0.0,
                1.0,
                -kPA * ds13 * xPA,
                -kTA * ds23 * xTA,
                kTA * ds23 * xTA + kPA * ds13 * xPA};
        J[4] = {0.0, -(Zc1 * dxLowLimit(a1, 0.0) * on1), 0.0, 0.0, 1.0, 0.0, 0.0};
        J[5] = {0.0, 0.0, -(Zc2 * dxLowLimit(a2, 0.0) * on2), 0.0, 0.0, 1.0, 0.0};
        J[6] = {0.0, 0.0, 0.0, -(Zc3 * dxLowLimit(a3, 0.0) * on3), 0.0, 0.0, 1.0};
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
    }
    _xv = s[0];
    _q1 = s[1];
    _q2 = s[2];
    _q3 = s[3];
    _pr1 = s[4];
    _pr2 = s[5];
    _pr3 = s[6];
    _delayed = delayedPart(p4);
    _p1.p() = _pr1;
    _p1.q() = _q1;
    _p2.p() = _pr2;
    _p2.q() = _q2;
    _p3.p() = _pr3;
    _p3.q() = _q3;
    _p4.p() = p4;
    _p4.q() = _q4;
    _xvOut.set(_xv);
}

} // namespace koppla::tlm
