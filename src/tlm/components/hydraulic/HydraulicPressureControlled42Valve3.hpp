#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/PressureControlledSpool.hpp"
#include "tlm/numerics/Hydraulics.hpp"

namespace koppla::tlm {

// Pressure controlled 4/2 valve without a closed position: P-A and B-T open in neutral, the pilot
// pressure at PC shifts to P-B and A-T (docs/components/HydraulicPressureControlled42Valve3.md).
class HydraulicPressureControlled42Valve3 final
    : public ComponentOf<HydraulicPressureControlled42Valve3, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPressureControlled42Valve3";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _pp, _pt, _pa, _pb, _pc;
    SignalIn _FsMin, _FsMax, _Cq, _rho, _d, _fPA, _fPB, _fBT, _fAT, _xvMax;
    SignalOut _xv;
    double _omegaH = 100.0, _deltaH = 1.0;
    PressureControlledSpool _spool;
    FlowRoot _flowRoot;
};

} // namespace koppla::tlm
