#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/PressureControlledSpool.hpp"
#include "tlm/numerics/Hydraulics.hpp"

namespace koppla::tlm {

// Pressure controlled 2/2 valve, open in neutral: the pilot pressure at PC closes P-A
// (docs/components/HydraulicPressureControlled22Valve2.md).
class HydraulicPressureControlled22Valve2 final
    : public ComponentOf<HydraulicPressureControlled22Valve2, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPressureControlled22Valve2";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _pp, _pa, _pc;
    SignalIn _FsMin, _FsMax, _Cq, _rho, _d, _fPA, _fBT, _xvMax;
    SignalOut _xv;
    double _omegaH = 100.0, _deltaH = 1.0;
    PressureControlledSpool _spool;
    FlowRoot _flowRoot;
};

} // namespace koppla::tlm
