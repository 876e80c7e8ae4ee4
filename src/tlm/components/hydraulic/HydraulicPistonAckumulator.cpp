#include "tlm/components/hydraulic/HydraulicPistonAckumulator.hpp"

#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/Newton.hpp"

#include <cmath>

namespace koppla::tlm {

void HydraulicPistonAckumulator::configure(Configurator& c) {
    c.description("Piston accumulator (piston mass, friction, polytropic gas), Q-type");
    c.powerPort("P1", _p1);
    c.input("Ap", "Piston area 1", "m2", 0.001, _Ap);
    c.input("SL", "Stroke", "m", 0.5, _SL);
    c.input("Bp", "Visc. friction coeff.", "N/m/s", 10.0, _Bp);
    c.input("ML", "Inertia", "kg", 1.0, _ML);
    c.input("kappa", "polytropic exp. of gas", "", 1.2, _kappa);
    c.input("p0", "Preload pressure", "N/m^2", 1e7, _p0);
    c.output("Va", "Gas volume", "m^3", _Va, 0.001);
    c.output("pa", "Ackumulator oil pressure", "Pa", _pa, 1e7);
    c.output("xmp", "Piston position (Set startvalue here!)", "m", _xmp, 0.0);
    c.output("vmp", "Piston speed", "m/s", _vmp, 0.0);
}

// The parts of the trapezoidal integrals of ML x'' + Bp x' = Ap (p1 - pa) that the next steps
// take from this one.
void HydraulicPistonAckumulator::updateDelayed(double Ap, double Bp, double ML) {
    const double dt = _timestep, dt2 = dt * dt;
    const double denX = 4.0 * ML + 2.0 * Bp * dt, denV = 2.0 * ML + Bp * dt;
    _d11 = (-2.0 * Ap * dt2 * _pr1 + 2.0 * Ap * dt2 * _pGas - 8.0 * ML * _x) / denX;
    _d12Newest =
        (-(Ap * dt2 * _pr1) + Ap * dt2 * _pGas + 4.0 * ML * _x - 2.0 * Bp * dt * _x) / denX;
    _d21 = (-(Ap * dt * _pr1) + Ap * dt * _pGas - 2.0 * ML * _v + Bp * dt * _v) / denV;
}

void HydraulicPistonAckumulator::initialize() {
    if (!(_ML() > 0.0)) fail("ML must be positive, got {}", _ML());
    if (!(_Ap() > 0.0)) fail("Ap must be positive, got {}", _Ap());
    if (!(_SL() > 0.0)) fail("SL must be positive, got {}", _SL());
    _pr1 = _p1.p();
    _q1 = _p1.q();
    _pGas = _pa.get();
    _x = _xmp.get();
    _v = _vmp.get();
    updateDelayed(_Ap(), _Bp(), _ML());
    _d12 = _d12Newest;
    step(_startTime); // Hopsan's generated component takes one step here
}

// ML x'' + Bp x' = Ap (p1 - pa), x limited to [0, SL] (there v is multiplied by Hopsan's
// dxLimit, 1e-9); the gas pa = p0 (SL/limit(SL - x, 0.001 SL, SL))^kappa; the oil flow
// q1 = -Ap v; p1 = max(c1 + Zc1 q1, 0). Two damped Newton iterations on these five equations
// from the previous step's solution, as Hopsan's generated code.
void HydraulicPistonAckumulator::step(double) {
    const double c1 = _p1.c(), Zc1 = _p1.Zc();
    const double Ap = _Ap(), SL = _SL(), Bp = _Bp(), ML = _ML(), kappa = _kappa(), p0 = _p0();
    const double dt = _timestep, dt2 = dt * dt;
    const double denX = 4.0 * ML + 2.0 * Bp * dt, denV = 2.0 * ML + Bp * dt;
    const double gasFull = p0 * std::pow(Ap * SL, kappa);
    std::array<double, 5> s{_x, _v, _q1, _pGas, _pr1};
    for (int iter = 1; iter <= 2; ++iter) {
        const double x = s[0], v = s[1], q1 = s[2], pa = s[3], p1 = s[4];
        const double a = Ap * dt2 * (p1 - pa) / denX - _d11 - _d12;
        const double aLim = limit(a, 0.0, SL);
        const double dA = dxLimit(a, 0.0, SL), dALim = dxLimit(aLim, 0.0, SL);
        const double gas = limit(SL - x, 0.001 * SL, SL);
        const double port = c1 + q1 * Zc1;
        std::array<double, 5> F{
            x - aLim,
            v - dALim * (-(Ap * dt * (-p1 + pa)) / denV - _d21),
            q1 + Ap * v,
            pa - gasFull / std::pow(Ap * gas, kappa),
            p1 - std::max(port, 0.0),
        };
        const double j03 = Ap * dt2 * dA / denX, j13 = Ap * dt * dALim / denV;
        NewtonMatrix<5> J{};
        J[0] = {1.0, 0.0, 0.0, j03, -j03};
        J[1] = {0.0, 1.0, 0.0, j13, -j13};
        J[2] = {0.0, Ap, 1.0, 0.0, 0.0};
        J[3] = {-(Ap * kappa * gasFull * dxLimit(SL - x, 0.001 * SL, SL) *
                  std::pow(Ap * gas, -1.0 - kappa)),
                0.0, 0.0, 1.0, 0.0};
        J[4] = {0.0, 0.0, -(Zc1 * dxLowLimit(port, 0.0)), 0.0, 1.0};
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
    }
    _x = s[0];
    _v = s[1];
    _q1 = s[2];
    _pGas = s[3];
    _pr1 = s[4];
    _d12 = _d12Newest; // the x integrator reaches two steps back
    updateDelayed(Ap, Bp, ML);
    _p1.p() = _pr1;
    _p1.q() = _q1;
    _Va.set(Ap * (SL - _x));
    _pa.set(_pGas);
    _xmp.set(_x);
    _vmp.set(_v);
}

} // namespace koppla::tlm
