#include "tlm/components/hydraulic/HydraulicValve416.hpp"

#include <cmath>

namespace koppla::tlm {

using compgen::limitEither;

void HydraulicValve416::configure(Configurator& c) {
    c.description("4/3 valve of four separately actuated edges (Hopsan's generated equations), "
                  "Q-type");
    c.powerPort("Pp", _pp, "Supply port");
    c.powerPort("Pt", _pt, "Tank port");
    c.powerPort("Pa", _pa, "Load port A");
    c.powerPort("Pb", _pb, "Load port B");
    c.input("xvpa", "Spool position", "m", 0.0, _xvpa);
    c.input("xvta", "Spool position", "m", 0.0, _xvta);
    c.input("xvpb", "Spool position", "m", 0.0, _xvpb);
    c.input("xvtb", "Spool position", "m", 0.0, _xvtb);
    c.input("rho", "Oil density", "kg/m3", 870.0, _rhoIn);
    c.input("Cq", "Flow coefficient.", "", 0.67, _CqIn);
    c.input("Sd", "spool diameter", "m", 0.001, _SdIn);
    c.input("Frpa", "Spool cricle fraction(P-A)", "", 1.0, _FrpaIn);
    c.input("Frta", "Spool cricle fraction(A-T)", "", 1.0, _FrtaIn);
    c.input("Frpb", "Spool cricle fraction(P-B)", "", 1.0, _FrpbIn);
    c.input("Frtb", "Spool cricle fraction(B-T)", "", 1.0, _FrtbIn);
    c.input("Xpa0", "Underlap", "m", 0.0, _Xpa0In);
    c.input("Xta0", "Underlap", "m", 0.0, _Xta0In);
    c.input("Xpb0", "Underlap", "m", 0.0, _Xpb0In);
    c.input("Xtb0", "Underlap", "m", 0.0, _Xtb0In);
    c.input("Xvmax", "Max opening", "m", 0.01, _XvmaxIn);
    c.input("plam", "Turbulence onset pressure", "Pa", 10000.0, _plamIn);
}

void HydraulicValve416::initialize() {
    if (!(_rhoIn() > 0.0)) fail("rho must be positive, got {}", _rhoIn());
    // Ks = Cq sqrt(2/rho) per unit area; Hopsan's generated code rounds pi to 3.14159.
    const double k = 3.14159 * 1.4142135623730951 * _CqIn() / std::sqrt(_rhoIn()) * _SdIn();
    _kpa = k * _FrpaIn();
    _kta = k * _FrtaIn();
    _kpb = k * _FrpbIn();
    _ktb = k * _FrtbIn();
    _Xpa0 = _Xpa0In();
    _Xta0 = _Xta0In();
    _Xpb0 = _Xpb0In();
    _Xtb0 = _Xtb0In();
    _Xvmax = _XvmaxIn();
    _plam = _plamIn();
    _state.load({_pp, _pt, _pa, _pb});
}

// Each edge opens by limit(X0 + x, 0, X0 + Xvmax) with its own position input and underlap.
void HydraulicValve416::step(double) {
    const double xvmax = _Xvmax;
    enum { P, T, A, B };
    const std::array edges{
        GeneratedEdge{P, A, _kpa * limitEither(_Xpa0 + _xvpa(), 0.0, _Xpa0 + xvmax)},
        GeneratedEdge{T, A, _kta * limitEither(_Xta0 + _xvta(), 0.0, _Xta0 + xvmax)},
        GeneratedEdge{P, B, _kpb * limitEither(_Xpb0 + _xvpb(), 0.0, _Xpb0 + xvmax)},
        GeneratedEdge{T, B, _ktb * limitEither(_Xtb0 + _xvtb(), 0.0, _Xtb0 + xvmax)},
    };
    if (!solveGeneratedEdges(std::array{_pp, _pt, _pa, _pb}, edges, _plam, _state))
        fail("singular Jacobian");
}

} // namespace koppla::tlm
