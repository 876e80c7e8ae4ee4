#include "tlm/components/hydraulic/HydraulicValve33.hpp"

#include <cmath>

namespace koppla::tlm {

using compgen::limitEither;

void HydraulicValve33::configure(Configurator& c) {
    c.description("3/3 directional valve, spool position as input (Hopsan's generated "
                  "equations), Q-type");
    c.powerPort("Pp", _pp, "Supply port");
    c.powerPort("Pt", _pt, "Tank port");
    c.powerPort("Pa", _pa, "Load port");
    c.input("xv", "Spool position", "m", 0.0, _xv);
    c.input("rho", "Oil density", "kg/m3", 870.0, _rhoIn);
    c.input("Cq", "Flow coefficient.", "", 0.67, _CqIn);
    c.input("Sd", "spool diameter", "m", 0.01, _SdIn);
    c.input("Frap", "Spool cricle fraction(P-A)", "", 1.0, _FrapIn);
    c.input("Frat", "Spool cricle fraction(A-T)", "", 1.0, _FratIn);
    c.input("Xap0", "Underlap", "m", 0.0, _Xap0In);
    c.input("Xat0", "Underlap", "m", 0.0, _Xat0In);
    c.input("Xvmax", "Max opening", "m", 0.01, _XvmaxIn);
    c.input("plam", "Turbulence onset pressure", "Pa", 10000.0, _plamIn);
}

void HydraulicValve33::initialize() {
    if (!(_rhoIn() > 0.0)) fail("rho must be positive, got {}", _rhoIn());
    // Ks = Cq sqrt(2/rho) per unit area; Hopsan's generated code rounds pi to 3.14159.
    const double Ks = 1.4142135623730951 * _CqIn() / std::sqrt(_rhoIn());
    _kpa = 3.14159 * _FrapIn() * Ks * _SdIn();
    _kat = 3.14159 * _FratIn() * Ks * _SdIn();
    _Xap0 = _Xap0In();
    _Xat0 = _Xat0In();
    _Xvmax = _XvmaxIn();
    _plam = _plamIn();
    _state.load({_pp, _pt, _pa});
}

// Openings limit(Xap0 + xv, 0, Xap0 + Xvmax) for P-A and limit(Xap0 - xv, 0, Xat0 + Xvmax) for
// T-A (Hopsan's generated code uses Xap0, not Xat0, in the second opening).
void HydraulicValve33::step(double) {
    const double xv = _xv();
    enum { P, T, A };
    const std::array edges{
        GeneratedEdge{P, A, _kpa * limitEither(_Xap0 + xv, 0.0, _Xap0 + _Xvmax)},
        GeneratedEdge{T, A, _kat * limitEither(_Xap0 - xv, 0.0, _Xat0 + _Xvmax)},
    };
    if (!solveGeneratedEdges(std::array{_pp, _pt, _pa}, edges, _plam, _state))
        fail("singular Jacobian");
}

} // namespace koppla::tlm
