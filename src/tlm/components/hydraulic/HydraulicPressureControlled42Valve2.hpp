#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/PressureControlledSpool.hpp"
#include "tlm/numerics/Hydraulics.hpp"

namespace koppla::tlm {

// Pressure controlled 4/2 valve, open in neutral: the pilot pressure at PC closes P-A and B-T
// (docs/components/HydraulicPressureControlled42Valve2.md).
class HydraulicPressureControlled42Valve2 final
    : public ComponentOf<HydraulicPressureControlled42Valve2, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPressureControlled42Valve2";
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
