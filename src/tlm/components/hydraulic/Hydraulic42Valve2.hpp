#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/ValveSpool.hpp"
#include "tlm/numerics/Hydraulics.hpp"

namespace koppla::tlm {

// Continuous 4/2 valve without a closed position: P-A and B-T open with the spool position in
// [0, x_vmax], P-B and A-T with x_vmax minus it (docs/components/Hydraulic42Valve2.md).
class Hydraulic42Valve2 final : public ComponentOf<Hydraulic42Valve2, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "Hydraulic42Valve2";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _pp, _pt, _pa, _pb;
    SignalIn _in, _Cq, _rho, _d, _fPA, _fPB, _fAT, _fBT, _xvMax;
    SignalOut _xv;
    double _omegaH = 100.0, _deltaH = 1.0;
    ValveSpool _spool;
    FlowRoot _flowRoot;
};

} // namespace koppla::tlm
