#include "tlm/components/hydraulic/HydraulicValve43LS.hpp"

#include <cmath>

namespace koppla::tlm {

using compgen::limitEither;

void HydraulicValve43LS::configure(Configurator& c) {
    c.description("4/3 directional valve with load-sensing port, spool position as input "
                  "(Hopsan's generated equations), Q-type");
    c.powerPort("Pp", _pp, "Supply port");
    c.powerPort("Pt", _pt, "Tank port");
    c.powerPort("Pa", _pa, "Load port A");
    c.powerPort("Pb", _pb, "Load port B");
    c.powerPort("Pls", _pls, "Load-sensing port");
    c.input("xv", "Spool position", "m", 0.0, _xv);
    c.input("rho", "Oil density", "kg/m3", 870.0, _rhoIn);
    c.input("Cq", "Flow coefficient.", "", 0.67, _CqIn);
    c.input("Sd", "spool diameter", "m", 0.01, _SdIn);
    c.input("Frap", "Spool cricle fraction(P-A)", "", 1.0, _FrapIn);
    c.input("Frat", "Spool cricle fraction(A-T)", "", 1.0, _FratIn);
    c.input("Frbp", "Spool cricle fraction(P-B)", "", 1.0, _FrbpIn);
    c.input("Frbt", "Spool cricle fraction(B-T)", "", 1.0, _FrbtIn);
    c.input("wls", "Area gradient LS-port", "m", 0.01, _wlsIn);
    c.input("Xap0", "Overlap", "m", 0.0003, _Xap0In);
    c.input("Xat0", "Overlap", "m", 0.0003, _Xat0In);
    c.input("Xbp0", "Overlap", "m", 0.0003, _Xbp0In);
    c.input("Xbt0", "Overlap", "m", 0.0003, _Xbt0In);
    c.input("Xlsa0", "Overlap", "m", 0.0003, _Xlsa0In);
    c.input("Xlsb0", "Overlap", "m", 0.0003, _Xlsb0In);
    c.input("Xls0", "Zero opening LS port", "m", 0.0003, _Xls0In);
    c.input("Xvmax", "Max valve opening", "m", 0.01, _XvmaxIn);
    c.input("Xvlsmax", "Max opening LS port", "m", 0.001, _XvlsmaxIn);
    c.input("plam", "Turbulence onset pressure", "Pa", 10000.0, _plamIn);
}

void HydraulicValve43LS::initialize() {
    if (!(_rhoIn() > 0.0)) fail("rho must be positive, got {}", _rhoIn());
    const double Ks = 1.4142135623730951 * _CqIn() / std::sqrt(_rhoIn());
    // Hopsan's generated code rounds pi to 3.14159 (the LS edges have no pi: wls is their width).
    _kpa = 3.14159 * _FrapIn() * Ks * _SdIn();
    _kta = 3.14159 * _FratIn() * Ks * _SdIn();
    _kpb = 3.14159 * _FrbpIn() * Ks * _SdIn();
    _ktb = 3.14159 * _FrbtIn() * Ks * _SdIn();
    _kls = Ks * _wlsIn();
    _Xap0 = _Xap0In();
    _Xat0 = _Xat0In();
    _Xbp0 = _Xbp0In();
    _Xbt0 = _Xbt0In();
    _Xlsa0 = _Xlsa0In();
    _Xlsb0 = _Xlsb0In();
    _Xls0 = _Xls0In();
    _Xvmax = _XvmaxIn();
    _Xvlsmax = _XvlsmaxIn();
    _plam = _plamIn();
    _state.load({_pp, _pt, _pa, _pb, _pls});
}

// Main openings past the overlaps (all measured from Xap0, as the generated code has them); the
// LS port sees A (xv > Xlsa0) or B (xv < -Xlsb0), and T in the centre band |xv| < Xls0. The LS
// edges enter only the LS port's flow balance (Hopsan).
void HydraulicValve43LS::step(double) {
    const double xv = _xv(), Xv = _Xvmax, Xls = _Xvlsmax;
    enum { P, T, A, B, LS };
    const std::array edges{
        GeneratedEdge{P, A, _kpa * limitEither(-_Xap0 + xv, 0.0, -_Xap0 + Xv)},
        GeneratedEdge{T, A, _kta * limitEither(-_Xap0 - xv, 0.0, -_Xat0 + Xv)},
        GeneratedEdge{P, B, _kpb * limitEither(-_Xap0 - xv, 0.0, -_Xbp0 + Xv)},
        GeneratedEdge{T, B, _ktb * limitEither(-_Xap0 + xv, 0.0, -_Xbt0 + Xv)},
        GeneratedEdge{LS, A, _kls * limitEither(-_Xlsa0 + xv, 0.0, -_Xlsa0 + Xls),
                      EdgeCounts::FromOnly},
        GeneratedEdge{LS, B, _kls * limitEither(-_Xlsb0 - xv, 0.0, -_Xlsb0 + Xls),
                      EdgeCounts::FromOnly},
        GeneratedEdge{LS, T, _kls * limitEither(_Xls0 - std::fabs(xv), 0.0, _Xls0),
                      EdgeCounts::FromOnly},
    };
    if (!solveGeneratedEdges(std::array{_pp, _pt, _pa, _pb, _pls}, edges, _plam, _state))
        fail("singular Jacobian");
}

} // namespace koppla::tlm
