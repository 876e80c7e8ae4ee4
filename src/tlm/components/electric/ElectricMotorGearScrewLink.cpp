#include "tlm/components/electric/ElectricMotorGearScrewLink.hpp"

#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

#include <cmath>

namespace koppla::tlm {

void ElectricMotorGearScrewLink::configure(Configurator& c) {
    c.description("Electric linear actuator with a link (motor, gear, screw, lever), Q-type");
    c.powerPort("Pel1", _p1);
    c.powerPort("Pel2", _p2);
    c.powerPort("Pmr1", _pm);
    c.input("gearRatio", "gearing w1/w2", "", 1.0, _gearRatio);
    c.input("Ke", "emf constant", "V/rpm", 0.13, _Ke); // Hopsan's unit string; used as V s/rad
    c.input("Ra", "motor resistance", "Resistance", 0.04, _Ra);
    c.input("Tm0", "zero speed friction of motor", "Nm", 0.0, _Tm0);
    c.input("wc", "Friction speed (for numerics)", "rad/s", 1.0, _wc);
    c.input("Bm", "Visc. fric. coeff., motor", "Nms/rad", 0.0012, _Bm);
    c.input("Jm", "Moment of inertia, motor", "MomentOfInertia", 1.0, _Jm);
    c.input("myg", "friction. coeff. of gear (at output)", "", 0.01, _myg);
    c.input("mys", "friction. coeff. of screw)", "", 0.001, _mys);
    c.input("BL", "Visc. fric. coeff., load", "Nms/rad", 0.0, _BL);
    c.input("JL", "Moment of inertia, load", "MomentOfInertia", 1.0, _JL);
    c.input("pitch", "gear ratio sf2/sfim", "m/rad", 0.0008, _pitch);
    c.input("thetamin", "min angle", "rad", -0.5, _thetamin);
    c.input("thetamax", "max angle", "rad", 0.5, _thetamax);
    c.input("la", "link length", "m", 0.08, _la);
    c.output("wm", "motor speed", "rad/s", _wm);
    c.output("tormg", "Generated motor torque", "Nm", _tormg);
    c.output("Pin", "Input power", "Nm", _Pin);    // Hopsan's unit string (W)
    c.output("Pout", "Output power", "Nm", _Pout); // (W)
}

// The parts of the trapezoidal integrals that the next steps take from this one (Hopsan's
// generated expressions).
void ElectricMotorGearScrewLink::updateDelayed(double g) {
    const double dt = _timestep, dt2 = dt * dt, Ke = _ke, Tm0 = _tm0, Bm = _bm, Jm = _jm;
    const double myg = _mg, mys = _ms, JL = _jl, p = _p, la = _l, i2 = _i2, T = _T, w = _w;
    const double p2 = p * p, g2 = g * g, la2 = la * la, th = _theta;
    const double L = limit(w / _wcc, -1.0, 1.0), aT = std::fabs(T);
    _d11 = (-2.0 * g * i2 * Ke * dt2 * p2 - 8.0 * JL * p2 * th - 8.0 * g * Jm * p2 * th +
            2.0 * dt2 * p2 * T + 2.0 * g2 * la2 * dt2 * w + 2.0 * Bm * g2 * dt2 * p2 * w +
            2.0 * g * dt2 * p2 * Tm0 * L + 2.0 * g2 * la2 * dt2 * myg * aT * L +
            2.0 * la2 * dt2 * mys * aT * L) /
           (4.0 * JL * p2 + 4.0 * g * Jm * p2);
    _d12Newest =
        (-(g * i2 * Ke * dt2 * p2) + 4.0 * JL * p2 * th + 4.0 * g * Jm * p2 * th + dt2 * p2 * T +
         g2 * la2 * dt2 * w + Bm * g2 * dt2 * p2 * w + g * dt2 * p2 * Tm0 * L +
         g2 * la2 * dt2 * myg * aT * L + la2 * dt2 * mys * aT * L) /
        (4.0 * JL * p2 + 4.0 * g * Jm * p2);
    _d21 = (-(g * i2 * Ke * dt * p2) + dt * p2 * T + g2 * la2 * dt * w - 2.0 * JL * p2 * w -
            2.0 * g * Jm * p2 * w + Bm * g2 * dt * p2 * w + g * dt * p2 * Tm0 * L +
            g2 * la2 * dt * myg * aT * L + la2 * dt * mys * aT * L) /
           (g2 * la2 * dt + 2.0 * JL * p2 + 2.0 * g * Jm * p2 + Bm * g2 * dt * p2);
}

void ElectricMotorGearScrewLink::initialize() {
    _ke = _Ke();
    _ra = _Ra();
    _tm0 = _Tm0();
    _wcc = _wc();
    _bm = _Bm();
    _jm = _Jm();
    _mg = _myg();
    _ms = _mys();
    _jl = _JL();
    _p = _pitch();
    _thMin = _thetamin();
    _thMax = _thetamax();
    _l = _la();
    if (!(_ra > 0.0)) fail("Ra must be positive, got {}", _ra);
    if (!(_p != 0.0)) fail("pitch must not be zero");
    if (!(_wcc > 0.0)) fail("wc must be positive, got {}", _wcc);
    if (!(_jl + _gearRatio() * _jm > 0.0)) fail("the inertia JL + gearRatio Jm must be positive");
    _u1 = _p1.U();
    _u2 = _p2.U();
    _i2 = _p2.I();
    _T = _pm.T();
    _theta = _pm.a();
    _w = _pm.w();
    _Je = _pm.Je();
    updateDelayed(_gearRatio());
    _d12 = _d12Newest;
}

// With the lever arm la and the screw pitch (the motor turns g la/pitch times the link):
// (JL + g Jm) theta'' + g^2 (la^2/pitch^2 + Bm) theta' = g Ke i - T - friction, theta limited to
// [thetamin, thetamax] (theta' multiplied by Hopsan's dxLimit, 1e-9, there), the friction
// (g Tm0 + la^2 (g^2 myg + mys) |T|/pitch^2) limit(w/wc, -1, 1); Ra i = u1 - u2 - g Ke la w/pitch;
// u1 = c1 - Zc1 i, u2 = c2 + Zc2 i, T = c_m + Zc_m w. Trapezoidal integrals as Hopsan's generated
// code (the angle's from one and two steps back), two damped Newton iterations per step from the
// previous solution.
void ElectricMotorGearScrewLink::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc(), c2 = _p2.c(), Zc2 = _p2.Zc();
    const double cm = _pm.c(), Zcm = _pm.Zc(), dt = _timestep, dt2 = dt * dt;
    const double g = _gearRatio(), Ke = _ke, Ra = _ra, Tm0 = _tm0, wc = _wcc, Bm = _bm;
    const double Jm = _jm, myg = _mg, mys = _ms, JL = _jl, p = _p, la = _l;
    const double p2 = p * p, g2 = g * g, la2 = la * la, JLg = JL + g * Jm;
    const double DV = 2.0 * JL * p2 + 2.0 * g * Jm * p2 + g2 * dt * (la2 + Bm * p2);
    std::array<double, 6> s{_theta, _w, _i2, _u1, _u2, _T};
    for (int iter = 1; iter <= 2; ++iter) {
        const double theta = s[0], w = s[1], i2 = s[2], u1 = s[3], u2 = s[4], T = s[5];
        const double L = limit(w / wc, -1.0, 1.0), dL = dxLimit(w / wc, -1.0, 1.0);
        const double frw = g * p2 * Tm0 + la2 * (g2 * myg + mys) * std::fabs(T);
        const double H = -(g * i2 * Ke * p2) + p2 * T + g2 * (la2 + Bm * p2) * w + frw * L;
        const double a = -(dt2 * H) / (4.0 * JLg * p2) - _d11 - _d12;
        const double aLim = limit(a, _thMin, _thMax);
        const double dA = dxLimit(a, _thMin, _thMax), dAL = dxLimit(aLim, _thMin, _thMax);
        const double vFree = -((dt * (p2 * (-(g * i2 * Ke) + T) + frw * L)) / DV) - _d21;
        const double dT = p2 + la2 * (g2 * myg + mys) * (T < 0.0 ? -1.0 : 1.0) * L;
        std::array<double, 6> F{
            theta - aLim,
            w - dAL * vFree,
            i2 + (p * (-u1 + u2) + g * Ke * la * w) / (p * Ra),
            -c1 + u1 + i2 * Zc1,
            -c2 + u2 - i2 * Zc2,
            -cm + T - w * Zcm,
        };
        NewtonMatrix<6> J{};
        J[0] = {1.0,
                (dt2 * (g2 * (la2 + Bm * p2) + (frw * dL) / wc) * dA) / (4.0 * JLg * p2),
                -(g * Ke * dt2 * dA) / (4.0 * JLg),
                0.0,
                0.0,
                (dt2 * dA * dT) / (4.0 * JLg * p2)};
        J[1] = {0.0,
                1.0 + (dt * frw * dL * dAL) / (DV * wc),
                -((g * Ke * dt * p2 * dAL) / DV),
                0.0,
                0.0,
                (dt * dAL * dT) / DV};
        J[2] = {0.0, (g * Ke * la) / (p * Ra), 1.0, -(1.0 / Ra), 1.0 / Ra, 0.0};
        J[3] = {0.0, 0.0, Zc1, 1.0, 0.0, 0.0};
        J[4] = {0.0, 0.0, -Zc2, 0.0, 1.0, 0.0};
        J[5] = {0.0, -Zcm, 0.0, 0.0, 0.0, 1.0};
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
    }
    _theta = s[0];
    _w = s[1];
    _i2 = s[2];
    _u1 = s[3];
    _u2 = s[4];
    _T = s[5];
    _d12 = _d12Newest; // the angle integrator reaches two steps back
    updateDelayed(g);
    _wm.set(g * _w);
    _tormg.set(_i2 * Ke - Bm * g * _w - Tm0 * limit(_w / wc, -1.0, 1.0));
    _Pin.set(_i2 * (_u1 - _u2));
    _Pout.set(_T * _w);
    _p1.U() = _u1;
    _p1.I() = -_i2;
    _p2.U() = _u2;
    _p2.I() = _i2;
    _pm.T() = _T;
    _pm.a() = _theta;
    _pm.w() = _w;
    _pm.Je() = _Je; // as Hopsan: the start value, written back every step
}

} // namespace koppla::tlm
