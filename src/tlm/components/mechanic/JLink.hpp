#pragma once
// The crank link of MechanicJLink and MechanicJLink2 (Hopsan's generated equations), shared:
// an inertia JL with damping BL turning at angle a2 (port Pmr2), and a crank of length `link`
// driving N translational ports (N = 1: Pm1; N = 2: Pm0 and Pm1, which move together) with
//   x = x0 - link sin(a2),  v = -link cos(a2) w2,
//   JL w2' + BL w2 = (sum f) link cos(a2) - T2,  f_i = c_i + Zc_i v,  T2 = c2 + Zc2 w2,
// the angle limited to [thetamin, thetamax]. Each step takes two damped Newton iterations from
// the previous solution with Hopsan's trapezoid parts; the angle's part reaches two steps back.
// (docs/components/MechanicJLink.md)

#include "tlm/Component.hpp"
#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

#include <array>
#include <cmath>

namespace koppla::tlm {

template <std::size_t N>
class CrankLink {
  public:
    struct Inputs {
        double JL, BL, link, x0, thetamin, thetamax;
    };

    void start(const std::array<MechanicNode, N>& pm, const RotationalNode& pr, const Inputs& in,
               double dt) {
        _w2 = pr.w();
        _a2 = pr.a();
        _T2 = pr.T();
        for (std::size_t i = 0; i < N; ++i) _f[i] = pm[i].f();
        _x = pm[N - 1].x();
        _v = pm[N - 1].v();
        parts(in, dt);
        _d22 = _d22Newest;
    }

    // Returns false on a singular Jacobian.
    bool step(const std::array<MechanicNode, N>& pm, const RotationalNode& pr, const Inputs& in,
              double dt) {
        constexpr std::size_t M = N + 3; // w2, a2, f..., T2
        const double JL = in.JL, BL = in.BL, L = in.link, lo = in.thetamin, hi = in.thetamax;
        const double den = 2.0 * JL + BL * dt, dt2 = dt * dt;
        const double c2 = pr.c(), Zc2 = pr.Zc();
        std::array<double, M> s{};
        s[0] = _w2;
        s[1] = _a2;
        for (std::size_t i = 0; i < N; ++i) s[2 + i] = _f[i];
        s[M - 1] = _T2;
        for (int iter = 1; iter <= 2; ++iter) {
            const double w2 = s[0], a2 = s[1], T2 = s[M - 1];
            double fsum = 0.0;
            for (std::size_t i = 0; i < N; ++i) fsum += s[2 + i];
            const double cs = std::cos(a2), sn = std::sin(a2);
            const double A = -(dt2 * (T2 + BL * w2 - fsum * L * cs)) / (4.0 * JL) - _d21 - _d22;
            const double Alim = limit(A, lo, hi);
            const double dA = dxLimit(A, lo, hi), dAlim = dxLimit(Alim, lo, hi);
            std::array<double, M> F{};
            F[0] = w2 - dAlim * (-((dt * (T2 - fsum * L * cs)) / den) - _d11);
            F[1] = a2 - Alim;
            for (std::size_t i = 0; i < N; ++i)
                F[2 + i] = -pm[i].c() + s[2 + i] + L * w2 * pm[i].Zc() * cs;
            F[M - 1] = -c2 + T2 - w2 * Zc2;
            NewtonMatrix<M> J{};
            J[0][0] = 1.0;
            J[0][1] = fsum * L * dt * dAlim * sn / den;
            J[1][0] = BL * dt2 * dA / (4.0 * JL);
            J[1][1] = 1.0 + fsum * L * dt2 * dA * sn / (4.0 * JL);
            for (std::size_t i = 0; i < N; ++i) {
                J[0][2 + i] = -((L * dt * cs * dAlim) / den);
                J[1][2 + i] = -(L * dt2 * cs * dA) / (4.0 * JL);
                J[2 + i][0] = L * pm[i].Zc() * cs;
                J[2 + i][1] = -(L * w2 * pm[i].Zc() * sn);
                J[2 + i][2 + i] = 1.0;
            }
            J[0][M - 1] = dt * dAlim / den;
            J[1][M - 1] = dt2 * dA / (4.0 * JL);
            J[M - 1][0] = -Zc2;
            J[M - 1][M - 1] = 1.0;
            if (!newtonUpdate(J, F, s, iter)) return false;
        }
        _w2 = s[0];
        _a2 = s[1];
        for (std::size_t i = 0; i < N; ++i) _f[i] = s[2 + i];
        _T2 = s[M - 1];
        _v = -(L * _w2 * std::cos(_a2));
        _x = in.x0 - L * std::sin(_a2);
        _d22 = _d22Newest; // before the new parts: two steps back
        parts(in, dt);
        const double sec = 1.0 / std::cos(_a2);
        const double me = JL * (sec * sec) / (L * L);
        for (std::size_t i = 0; i < N; ++i) {
            pm[i].f() = _f[i];
            pm[i].x() = _x;
            pm[i].v() = _v;
            pm[i].me() = me;
        }
        pr.T() = _T2;
        pr.a() = _a2;
        pr.w() = _w2;
        pr.Je() = JL;
        return true;
    }

  private:
    void parts(const Inputs& in, double dt) {
        const double JL = in.JL, BL = in.BL, L = in.link, dt2 = dt * dt;
        double fsum = 0.0;
        for (std::size_t i = 0; i < N; ++i) fsum += _f[i];
        const double fl = fsum * L * std::cos(_a2);
        _d11 = (dt * _T2 - 2.0 * JL * _w2 + BL * dt * _w2 - fl * dt) / (2.0 * JL + BL * dt);
        _d21 = (-8.0 * JL * _a2 + 2.0 * dt2 * _T2 + 2.0 * BL * dt2 * _w2 - 2.0 * fl * dt2) /
               (4.0 * JL);
        _d22Newest = (4.0 * JL * _a2 + dt2 * _T2 + BL * dt2 * _w2 - fl * dt2) / (4.0 * JL);
    }

    double _w2 = 0.0, _a2 = 0.0, _T2 = 0.0, _x = 0.0, _v = 0.0;
    std::array<double, N> _f{};
    double _d11 = 0.0, _d21 = 0.0, _d22 = 0.0, _d22Newest = 0.0;
};

} // namespace koppla::tlm
