#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/GeneratedValveEdges.hpp"

namespace koppla::tlm {

// 4/3 valve of four independently actuated metering edges (P-A, T-A, P-B, T-B, each with its own
// position input) with a laminar region, solved by Newton iterations as Hopsan's generated
// component (docs/components/HydraulicValve416.md).
class HydraulicValve416 final : public ComponentOf<HydraulicValve416, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicValve416";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _pp, _pt, _pa, _pb;
    SignalIn _xvpa, _xvta, _xvpb, _xvtb, _rhoIn, _CqIn, _SdIn, _FrpaIn, _FrtaIn, _FrpbIn, _FrtbIn,
        _Xpa0In, _Xta0In, _Xpb0In, _Xtb0In, _XvmaxIn, _plamIn;
    // Parameters as read at the start (Hopsan reads them once).
    double _kpa = 0.0, _kta = 0.0, _kpb = 0.0, _ktb = 0.0;
    double _Xpa0 = 0.0, _Xta0 = 0.0, _Xpb0 = 0.0, _Xtb0 = 0.0, _Xvmax = 0.0, _plam = 0.0;
    GeneratedPortState<4> _state;
};

} // namespace koppla::tlm
