#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/GeneratedValveEdges.hpp"

namespace koppla::tlm {

// 6/3 open-centre directional valve: a 4/3 valve plus an open-centre gallery Pocp -> Poct that
// closes as the spool leaves the centre, the spool position as input, metering edges with a
// laminar region, solved by Newton iterations as Hopsan's generated component
// (docs/components/HydraulicValve63OC.md).
class HydraulicValve63OC final : public ComponentOf<HydraulicValve63OC, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicValve63OC";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _pp, _pt, _pa, _pb, _pocp, _poct;
    SignalIn _xv, _rhoIn, _CqIn, _SdIn, _FrapIn, _FratIn, _FrbpIn, _FrbtIn, _FrocIn, _Xap0In,
        _Xat0In, _Xbp0In, _Xbt0In, _Xoc0In, _XvmaxIn, _plamIn;
    // Parameters as read at the start (Hopsan reads them once).
    double _kpa = 0.0, _kta = 0.0, _kpb = 0.0, _ktb = 0.0, _koc = 0.0;
    double _Xap0 = 0.0, _Xat0 = 0.0, _Xbp0 = 0.0, _Xbt0 = 0.0, _Xoc0 = 0.0, _Xvmax = 0.0;
    double _plam = 0.0;
    GeneratedPortState<6> _state;
};

} // namespace koppla::tlm
