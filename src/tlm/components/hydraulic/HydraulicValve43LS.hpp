#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/GeneratedValveEdges.hpp"

namespace koppla::tlm {

// 4/3 directional valve with a load-sensing port, the spool position as input, metering edges
// with a laminar region, solved by Newton iterations as Hopsan's generated component
// (docs/components/HydraulicValve43LS.md).
class HydraulicValve43LS final : public ComponentOf<HydraulicValve43LS, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicValve43LS";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _pp, _pt, _pa, _pb, _pls;
    SignalIn _xv, _rhoIn, _CqIn, _SdIn, _FrapIn, _FratIn, _FrbpIn, _FrbtIn, _wlsIn, _Xap0In,
        _Xat0In, _Xbp0In, _Xbt0In, _Xlsa0In, _Xlsb0In, _Xls0In, _XvmaxIn, _XvlsmaxIn, _plamIn;
    // Parameters as read at the start (Hopsan reads them once).
    double _kpa = 0.0, _kta = 0.0, _kpb = 0.0, _ktb = 0.0, _kls = 0.0;
    double _Xap0 = 0.0, _Xat0 = 0.0, _Xbp0 = 0.0, _Xbt0 = 0.0, _Xlsa0 = 0.0, _Xlsb0 = 0.0;
    double _Xls0 = 0.0, _Xvmax = 0.0, _Xvlsmax = 0.0, _plam = 0.0;
    GeneratedPortState<5> _state;
};

} // namespace koppla::tlm
