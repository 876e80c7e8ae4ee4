#include "tlm/components/hydraulic/HydraulicValve63OC.hpp"

#include <cmath>

namespace koppla::tlm {

using compgen::limitEither;

void HydraulicValve63OC::configure(Configurator& c) {
    c.description("6/3 open-centre directional valve, spool position as input (Hopsan's "
                  "generated equations), Q-type");
    c.powerPort("Pp", _pp, "Supply port");
    c.powerPort("Pt", _pt, "Tank port");
    c.powerPort("Pa", _pa, "Load port A");
    c.powerPort("Pb", _pb, "Load port B");
    c.powerPort("Pocp", _pocp, "Open-centre inlet");
    c.powerPort("Poct", _poct, "Open-centre outlet");
    c.input("xv", "Spool position", "m", 0.0, _xv);
    c.input("rho", "Oil density", "kg/m3", 870.0, _rhoIn);
    c.input("Cq", "Flow coefficient.", "", 0.67, _CqIn);
    c.input("Sd", "spool diameter", "m", 0.015, _SdIn);
    c.input("Frap", "Spool cricle fraction(P-A)", "", 1.0, _FrapIn);
    c.input("Frat", "Spool cricle fraction(A-T)", "", 1.0, _FratIn);
    c.input("Frbp", "Spool cricle fraction(P-B)", "", 1.0, _FrbpIn);
    c.input("Frbt", "Spool cricle fraction(B-T)", "", 1.0, _FrbtIn);
    c.input("Froc", "Spool cricle fraction(OC)", "", 1.0, _FrocIn);
    c.input("Xap0", "Overlap", "m", 0.0, _Xap0In);
    c.input("Xat0", "Overlap", "m", 0.0, _Xat0In);
    c.input("Xbp0", "Overlap", "m", 0.0, _Xbp0In);
    c.input("Xbt0", "Overlap", "m", 0.0, _Xbt0In);
    c.input("Xoc0", "Underlap oc port", "m", 0.0, _Xoc0In);
    c.input("Xvmax", "Max valve opening", "m", 0.01, _XvmaxIn);
    c.input("plam", "Turbulence onset pressure", "Pa", 10000.0, _plamIn);
}

void HydraulicValve63OC::initialize() {
    if (!(_rhoIn() > 0.0)) fail("rho must be positive, got {}", _rhoIn());
    // Ks = Cq sqrt(2/rho) per unit area; Hopsan's generated code rounds pi to 3.14159.
    const double k = 3.14159 * 1.4142135623730951 * _CqIn() / std::sqrt(_rhoIn()) * _SdIn();
    _kpa = k * _FrapIn();
    _kta = k * _FratIn();
    _kpb = k * _FrbpIn();
    _ktb = k * _FrbtIn();
    _koc = k * _FrocIn();
    _Xap0 = _Xap0In();
    _Xat0 = _Xat0In();
    _Xbp0 = _Xbp0In();
    _Xbt0 = _Xbt0In();
    _Xoc0 = _Xoc0In();
    _Xvmax = _XvmaxIn();
    _plam = _plamIn();
    _state.load({_pp, _pt, _pa, _pb, _pocp, _poct});
}

// Main openings past the overlaps (all measured from Xap0, as the generated code has them); the
// open centre Pocp -> Poct is open by Xoc0 - |xv|. Its flow enters only Poct's balance; Pocp's
// flow is set to minus Poct's after each iteration (Hopsan).
void HydraulicValve63OC::step(double) {
    const double xv = _xv(), Xv = _Xvmax;
    enum { P, T, A, B, OCP, OCT };
    const std::array edges{
        GeneratedEdge{P, A, _kpa * limitEither(-_Xap0 + xv, 0.0, -_Xap0 + Xv)},
        GeneratedEdge{T, A, _kta * limitEither(-_Xap0 - xv, 0.0, -_Xat0 + Xv)},
        GeneratedEdge{P, B, _kpb * limitEither(-_Xap0 - xv, 0.0, -_Xbp0 + Xv)},
        GeneratedEdge{T, B, _ktb * limitEither(-_Xap0 + xv, 0.0, -_Xbt0 + Xv)},
        GeneratedEdge{OCP, OCT, _koc * limitEither(_Xoc0 - std::fabs(xv), 0.0, _Xoc0),
                      EdgeCounts::ToOnly},
    };
    if (!solveGeneratedEdges(std::array{_pp, _pt, _pa, _pb, _pocp, _poct}, edges, _plam, _state,
                             LaggedFlow{OCP, OCT}))
        fail("singular Jacobian");
}

} // namespace koppla::tlm
