#pragma once
// The DC motor with gearbox of Hopsan's generated ElectricMotor and ElectricMotorGear
// (ElectricMotor is the case gearRatio = 1, JL = BL = myfric = 0). Unknowns w, theta (load side),
// i2, u1, u2, T:
//   (JL + g^2 Jm) w' + (BL + g^2 Bm) w = g Ke i2 - T - (g Tm0 + myfric |T|) limit(w/wc, -1, 1),
//   theta' = w,  Ra i2 = u1 - u2 - g Ke w,  u1 = c1 - Zc1 i2,  u2 = c2 + Zc2 i2,  T = cm + Zcm w,
// the integrals by the trapezoidal rule, solved with two damped Newton iterations from the
// previous step's solution (docs/components/ElectricMotor.md).

#include "tlm/Node.hpp"
#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

#include <cmath>

namespace koppla::tlm {

struct ElectricMotorParameters {
    double Ke = 0.0, Ra = 1.0, Tm0 = 0.0, wc = 1.0, Bm = 0.0, Jm = 1.0;
    double BL = 0.0, JL = 0.0, myfric = 0.0;
};

class ElectricMotorKernel {
public:
    // Starts from the ports' start values.
    void initialize(const ElectricNode& p1, const ElectricNode& p2, const RotationalNode& pm,
                    const ElectricMotorParameters& k, double g, double dt) {
        _u1 = p1.U();
        _u2 = p2.U();
        _i2 = p2.I();
        _T = pm.T();
        _theta = pm.a();
        _w = pm.w();
        _Je = pm.Je();
        _dt = dt;
        updateDelayed(k, g);
    }

    // Returns false on a singular Jacobian.
    bool step(const ElectricNode& p1, const ElectricNode& p2, const RotationalNode& pm,
              const ElectricMotorParameters& k, double g) {
        const double c1 = p1.c(), Zc1 = p1.Zc(), c2 = p2.c(), Zc2 = p2.Zc();
        const double cm = pm.c(), Zcm = pm.Zc(), dt = _dt;
        const double den = 2.0 * k.JL + k.BL * dt + g * g * (2.0 * k.Jm + k.Bm * dt);
        std::array<double, 6> s{_w, _theta, _i2, _u1, _u2, _T};
        for (int iter = 1; iter <= 2; ++iter) {
            const double w = s[0], theta = s[1], i2 = s[2], u1 = s[3], u2 = s[4], T = s[5];
            const double lw = limit(w / k.wc, -1.0, 1.0), dlw = dxLimit(w / k.wc, -1.0, 1.0);
            const double fric = g * k.Tm0 + k.myfric * std::fabs(T);
            std::array<double, 6> F{
                w + dt * (-g * i2 * k.Ke + T + fric * lw) / den + _d1,
                theta - dt * w / 2.0 + _d2,
                i2 + (-u1 + u2 + g * k.Ke * w) / k.Ra,
                -c1 + u1 + i2 * Zc1,
                -c2 + u2 - i2 * Zc2,
                -cm + T - w * Zcm,
            };
            NewtonMatrix<6> J{};
            J[0] = {1.0 + dt * fric * dlw / (den * k.wc),      0.0, -g * k.Ke * dt / den, 0.0, 0.0,
                    dt * (1.0 + k.myfric * sign(T) * lw) / den};
            J[1] = {-dt / 2.0, 1.0, 0.0, 0.0, 0.0, 0.0};
            J[2] = {g * k.Ke / k.Ra, 0.0, 1.0, -1.0 / k.Ra, 1.0 / k.Ra, 0.0};
            J[3] = {0.0, 0.0, Zc1, 1.0, 0.0, 0.0};
            J[4] = {0.0, 0.0, -Zc2, 0.0, 1.0, 0.0};
            J[5] = {-Zcm, 0.0, 0.0, 0.0, 0.0, 1.0};
            if (!newtonUpdate(J, F, s, iter)) return false;
        }
        _w = s[0];
        _theta = s[1];
        _i2 = s[2];
        _u1 = s[3];
        _u2 = s[4];
        _T = s[5];
        updateDelayed(k, g);
        p1.U() = _u1;
        p1.I() = -_i2;
        p2.U() = _u2;
        p2.I() = _i2;
        pm.T() = _T;
        pm.a() = _theta;
        pm.w() = _w;
        pm.Je() = _Je; // as Hopsan: the start value, written back every step
        return true;
    }

    double w() const { return _w; }
    double i2() const { return _i2; }
    double u1() const { return _u1; }
    double u2() const { return _u2; }
    double T() const { return _T; }
    double limitedSpeed(double wc) const { return limit(_w / wc, -1.0, 1.0); }

private:
    // The parts of the trapezoidal integrals that the next step takes from this one.
    void updateDelayed(const ElectricMotorParameters& k, double g) {
        const double dt = _dt, g2 = g * g, lw = limit(_w / k.wc, -1.0, 1.0);
        _d1 = (-g * _i2 * k.Ke * dt + dt * _T - 2.0 * k.JL * _w - 2.0 * g2 * k.Jm * _w +
               k.BL * dt * _w + k.Bm * g2 * dt * _w + g * dt * k.Tm0 * lw +
               dt * k.myfric * std::fabs(_T) * lw) /
              (2.0 * k.JL + 2.0 * g2 * k.Jm + k.BL * dt + k.Bm * g2 * dt);
        _d2 = (-2.0 * _theta - dt * _w) / 2.0;
    }

    double _dt = 0.0;
    double _w = 0.0, _theta = 0.0, _i2 = 0.0, _u1 = 0.0, _u2 = 0.0, _T = 0.0, _Je = 0.0;
    double _d1 = 0.0, _d2 = 0.0;
};

} // namespace koppla::tlm
