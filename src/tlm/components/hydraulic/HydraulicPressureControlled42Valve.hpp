#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/PressureControlledSpool.hpp"
#include "tlm/numerics/Hydraulics.hpp"

namespace koppla::tlm {

// Pressure controlled 4/2 valve, closed in neutral: the pilot pressure at PC opens P-A and B-T
// (docs/components/HydraulicPressureControlled42Valve.md).
class HydraulicPressureControlled42Valve final
    : public ComponentOf<HydraulicPressureControlled42Valve, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPressureControlled42Valve";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _pp, _pt, _pa, _pb, _pc;
    SignalIn _FsMin, _FsMax, _Cq, _rho, _d, _fPA, _fBT, _xvMax;
    SignalOut _xv;
    double _omegaH = 100.0, _deltaH = 1.0;
    PressureControlledSpool _spool;
    FlowRoot _flowRoot;
};

} // namespace koppla::tlm
