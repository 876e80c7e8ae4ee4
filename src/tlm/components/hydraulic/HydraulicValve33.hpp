#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/GeneratedValveEdges.hpp"

namespace koppla::tlm {

// 3/3 directional valve with the spool position as input, metering edges P-A and T-A with a
// laminar region, solved by Newton iterations as Hopsan's generated component
// (docs/components/HydraulicValve33.md).
class HydraulicValve33 final : public ComponentOf<HydraulicValve33, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicValve33";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _pp, _pt, _pa;
    SignalIn _xv, _rhoIn, _CqIn, _SdIn, _FrapIn, _FratIn, _Xap0In, _Xat0In, _XvmaxIn, _plamIn;
    // Parameters as read at the start (Hopsan reads them once).
    double _kpa = 0.0, _kat = 0.0, _Xap0 = 0.0, _Xat0 = 0.0, _Xvmax = 0.0, _plam = 0.0;
    GeneratedPortState<3> _state;
};

} // namespace koppla::tlm
