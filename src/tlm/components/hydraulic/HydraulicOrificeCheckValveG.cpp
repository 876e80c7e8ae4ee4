#include "tlm/components/hydraulic/HydraulicOrificeCheckValveG.hpp"

#include "tlm/components/hydraulic/GeneratedValveFunctions.hpp"
#include "tlm/numerics/Newton.hpp"

#include <cmath>

namespace koppla::tlm {

using compgen::dxAbs;
using compgen::lowLimit;

void HydraulicOrificeCheckValveG::configure(Configurator& c) {
    c.description("Orifice with a parallel check valve (Hopsan's generated equations), Q-type");
    c.powerPort("Pp", _pp);
    c.powerPort("Pc", _pc);
    c.input("Ao", "Otifice area", "m2", 0.0003, _Ao);
    c.input("dh", "Orifice hydraulic diameter", "m", 0.3, _dh);
    c.input("lo", "Length", "m", 0.001, _lo);
    c.input("rho", "Oil density", "kg/m3", 870.0, _rho);
    c.input("visc", "Dynamic viscosity ", "Ns/m2", 0.12, _visc);
    c.input("Cdt", "Turbulent flow coefficient.", "", 0.67, _Cdt);
    c.input("del", "Flow coefficient.", "", 0.02, _del);
    c.input("Ab", "back valve area", "m2", 0.0001, _Ab);
    c.input("dhb", "back valve hydraulic diameter", "m", 0.0001, _dhb);
    c.output("Ro", "Rynolds number", "", _Ro, 0.0);
    c.output("DRL", "dh Ro/lo", "", _DRL, 0.0);
    c.output("Cd", "Discharge coeff", "", _Cd, 0.611);
}

// Hopsan's generated initialize() takes one step already (with the start values of the waves).
void HydraulicOrificeCheckValveG::initialize() {
    _qp = _pp.q();
    _prp = _pp.p();
    _prc = _pc.p();
    step(0.0);
}

// Unknowns qp, pp, pc; two damped Newton iterations from the previous step's solution:
//   qp = -2 A (pp - pc) / sqrt(S),  A = Ao if pc >= pp else Ab,
//   S = (Cdt^2 (dh + 96 del^2 lo)^2 visc^2 + 2 del^4 dh^4 rho |pc - pp|) / (Cdt^2 del^4 dh^4)
//   (laminar q = 2 A del^2 dh^2 dp / ((dh + 96 del^2 lo) visc) for small dp, turbulent
//   q = Cdt A sqrt(2 |dp| / rho) for large), pp = max(cp + Zcp qp, 0), pc = max(cc - Zcc qp, 0).
void HydraulicOrificeCheckValveG::step(double) {
    const double cp = _pp.c(), Zcp = _pp.Zc(), cc = _pc.c(), Zcc = _pc.Zc();
    const double Ao = _Ao(), dh = _dh(), lo = _lo(), rho = _rho(), visc = _visc(), Cdt = _Cdt();
    const double del = _del(), Ab = _Ab();
    const double del2 = del * del, del4 = del2 * del2, dh4 = dh * dh * dh * dh;
    const double lam = Cdt * (dh + 96.0 * del2 * lo) * visc;
    const double scale = Cdt * Cdt * del4 * dh4;
    std::array<double, 3> s{_qp, _prp, _prc};
    for (int iter = 1; iter <= 2; ++iter) {
        const double qp = s[0], pp = s[1], pc = s[2];
        const double A = pc - pp >= 0.0 ? Ao : Ab;
        const double S = (lam * lam + 2.0 * del4 * dh4 * rho * std::fabs(pc - pp)) / scale;
        const double rootS = std::sqrt(S);
        const double dq = 2.0 * A / rootS +
                          (2.0 * (pp - pc) * rho * dxAbs(pc - pp) * A) / (Cdt * Cdt * S * rootS);
        std::array<double, 3> F{
            qp + (2.0 * (pp - pc) * A) / rootS,
            pp - lowLimit(cp + qp * Zcp, 0.0),
            pc - lowLimit(cc - qp * Zcc, 0.0),
        };
        NewtonMatrix<3> J{};
        J[0] = {1.0, dq, -dq};
        J[1] = {-(Zcp * dxLowLimit(cp + qp * Zcp, 0.0)), 1.0, 0.0};
        J[2] = {Zcc * dxLowLimit(cc - qp * Zcc, 0.0), 0.0, 1.0};
        if (!newtonUpdate(J, F, s, iter)) fail("singular Jacobian");
    }
    _qp = s[0];
    _prp = s[1];
    _prc = s[2];
    const double Ro = (dh * rho * std::fabs(_qp)) / ((Ao + 0.1 * 0.1 * dh * dh) * visc);
    _Ro.set(Ro);
    _DRL.set((dh * Ro) / (0.1 * dh + lo));
    _Cd.set(std::fabs(_qp) /
            (std::sqrt(2.0) * Ao * std::sqrt((0.1 + std::fabs(_prc - _prp)) / rho)));
    _pp.p() = _prp;
    _pp.q() = _qp;
    _pc.p() = _prc;
    _pc.q() = -_qp;
}

} // namespace koppla::tlm
