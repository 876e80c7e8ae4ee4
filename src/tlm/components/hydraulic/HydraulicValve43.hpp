#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/GeneratedValveEdges.hpp"

namespace koppla::tlm {

// 4/3 directional valve with the spool position as input, four metering edges with a laminar
// region and flow-force outputs, solved by Newton iterations as Hopsan's generated component
// (docs/components/HydraulicValve43.md).
class HydraulicValve43 final : public ComponentOf<HydraulicValve43, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicValve43";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _pp, _pt, _pa, _pb;
    SignalIn _xv, _rhoIn, _CqIn, _SdIn, _FrapIn, _FratIn, _FrbpIn, _FrbtIn, _Xap0In, _Xat0In,
        _Xbp0In, _Xbt0In, _thetapa1In, _thetata1In, _thetapb1In, _thetatb1In, _X0fIn, _XvmaxIn,
        _plamIn;
    SignalOut _ffpa, _ffta, _ffpb, _fftb, _ff;
    // Parameters as read at the start (Hopsan reads them once).
    double _Cq = 0.0, _Sd = 0.0, _Ks = 0.0;
    double _Frap = 0.0, _Frat = 0.0, _Frbp = 0.0, _Frbt = 0.0;
    double _Xap0 = 0.0, _Xat0 = 0.0, _Xbp0 = 0.0, _Xbt0 = 0.0, _Xvmax = 0.0, _X0f = 0.0;
    double _thetapa1 = 0.0, _thetata1 = 0.0, _thetapb1 = 0.0, _thetatb1 = 0.0, _plam = 0.0;
    GeneratedPortState<4> _state;
};

} // namespace koppla::tlm
