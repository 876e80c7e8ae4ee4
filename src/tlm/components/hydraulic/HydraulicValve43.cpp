#include "tlm/components/hydraulic/HydraulicValve43.hpp"

#include <cmath>

namespace koppla::tlm {

using compgen::limitEither;

void HydraulicValve43::configure(Configurator& c) {
    c.description("4/3 directional valve, spool position as input (Hopsan's generated "
                  "equations), Q-type");
    c.powerPort("Pp", _pp, "Supply port");
    c.powerPort("Pt", _pt, "Tank port");
    c.powerPort("Pa", _pa, "Load port A");
    c.powerPort("Pb", _pb, "Load port B");
    c.input("xv", "Spool position", "m", 0.0, _xv);
    c.input("rho", "Oil density", "kg/m3", 870.0, _rhoIn);
    c.input("Cq", "Flow coefficient.", "", 0.67, _CqIn);
    c.input("Sd", "spool diameter", "m", 0.01, _SdIn);
    c.input("Frap", "Spool circle fraction(P-A)", "", 1.0, _FrapIn);
    c.input("Frat", "Spool circle fraction(A-T)", "", 1.0, _FratIn);
    c.input("Frbp", "Spool circle fraction(P-B)", "", 1.0, _FrbpIn);
    c.input("Frbt", "Spool circle fraction(B-T)", "", 1.0, _FrbtIn);
    c.input("Xap0", "Underlap", "m", 0.0, _Xap0In);
    c.input("Xat0", "Underlap", "m", 0.0, _Xat0In);
    c.input("Xbp0", "Underlap", "m", 0.0, _Xbp0In);
    c.input("Xbt0", "Underlap", "m", 0.0, _Xbt0In);
    c.input("thetapa1", "flow angle pa", "rad", 1.17, _thetapa1In);
    c.input("thetata1", "flow angle ta", "rad", 1.17, _thetata1In);
    c.input("thetapb1", "flow angle pb", "rad", 1.17, _thetapb1In);
    c.input("thetatb1", "flow angle tb", "rad", 1.17, _thetatb1In);
    c.input("X0f", "flow force distance", "m", 0.0001, _X0fIn);
    c.input("Xvmax", "Max opening", "m", 0.01, _XvmaxIn);
    c.input("plam", "Turbulence onset pressure", "Pa", 10000.0, _plamIn);
    c.output("ffpa", "flow force pa", "N", _ffpa, 0.0);
    c.output("ffta", "flow force ta", "N", _ffta, 0.0);
    c.output("ffpb", "flow force pb", "N", _ffpb, 0.0);
    c.output("fftb", "flow force tb", "N", _fftb, 0.0);
    c.output("ff", "Total flow force", "N", _ff, 0.0);
}

void HydraulicValve43::initialize() {
    if (!(_rhoIn() > 0.0)) fail("rho must be positive, got {}", _rhoIn());
    _Cq = _CqIn();
    _Sd = _SdIn();
    _Ks = 1.4142135623730951 * _Cq / std::sqrt(_rhoIn());
    _Frap = _FrapIn();
    _Frat = _FratIn();
    _Frbp = _FrbpIn();
    _Frbt = _FrbtIn();
    _Xap0 = _Xap0In();
    _Xat0 = _Xat0In();
    _Xbp0 = _Xbp0In();
    _Xbt0 = _Xbt0In();
    _Xvmax = _XvmaxIn();
    _X0f = _X0fIn();
    _thetapa1 = _thetapa1In();
    _thetata1 = _thetata1In();
    _thetapb1 = _thetapb1In();
    _thetatb1 = _thetatb1In();
    _plam = _plamIn();
    _state.load({_pp, _pt, _pa, _pb});
}

namespace {
// The flow force of one edge with opening x: its jet angle turns from 0 to theta as the opening
// grows past X0f (Hopsan's 2.71828 and 6.28319 kept).
double flowForce(double Cq, double Fr, double dp, double Sd, double x, double X0f, double theta) {
    return 6.28319 * Cq * Fr * dp * Sd * std::cos((1.0 - std::pow(2.71828, -x / X0f)) * theta) * x;
}
} // namespace

// Openings (Hopsan's generated code measures all four from Xap0, the other underlaps only shift
// the upper limits): P-A and T-B limit(Xap0 + xv, 0, X + Xvmax), T-A and P-B
// limit(Xap0 - xv, 0, X + Xvmax).
void HydraulicValve43::step(double) {
    const double xv = _xv();
    const double xpa = limitEither(_Xap0 + xv, 0.0, _Xap0 + _Xvmax);
    const double xta = limitEither(_Xap0 - xv, 0.0, _Xat0 + _Xvmax);
    const double xpb = limitEither(_Xap0 - xv, 0.0, _Xbp0 + _Xvmax);
    const double xtb = limitEither(_Xap0 + xv, 0.0, _Xbt0 + _Xvmax);
    const double k = 3.14159 * _Ks * _Sd; // pi rounded as the generated code has it
    enum { P, T, A, B };
    const std::array edges{
        GeneratedEdge{P, A, k * _Frap * xpa},
        GeneratedEdge{T, A, k * _Frat * xta},
        GeneratedEdge{P, B, k * _Frbp * xpb},
        GeneratedEdge{T, B, k * _Frbt * xtb},
    };
    if (!solveGeneratedEdges(std::array{_pp, _pt, _pa, _pb}, edges, _plam, _state))
        fail("singular Jacobian");
    const auto& p = _state.p;
    const double ffpa = -flowForce(_Cq, _Frap, p[P] - p[A], _Sd, xpa, _X0f, _thetapa1);
    const double ffta = -flowForce(_Cq, _Frat, p[T] - p[A], _Sd, xta, _X0f, _thetata1);
    const double ffpb = flowForce(_Cq, _Frbp, p[P] - p[B], _Sd, xpb, _X0f, _thetapb1);
    const double fftb = flowForce(_Cq, _Frbt, p[T] - p[B], _Sd, xtb, _X0f, _thetatb1);
    _ffpa.set(ffpa);
    _ffta.set(ffta);
    _ffpb.set(ffpb);
    _fftb.set(fftb);
    _ff.set(ffpa + ffpb + ffta + fftb);
}

} // namespace koppla::tlm
