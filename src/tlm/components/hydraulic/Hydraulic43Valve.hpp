#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/ValveSpool.hpp"
#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// Closed-centre 4/3 directional valve: 2nd-order spool dynamics and four turbulent metering
// edges P-A, P-B, A-T, B-T with individual overlaps (docs/components/Hydraulic43Valve.md).
class Hydraulic43Valve final : public ComponentOf<Hydraulic43Valve, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "Hydraulic43Valve";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _pp, _pt, _pa, _pb;
    SignalIn _in, _Cq, _rho, _d, _fPA, _fPB, _fAT, _fBT, _xPA, _xPB, _xAT, _xBT, _xvMax;
    SignalOut _xv;
    double _omegaH = 100.0, _deltaH = 1.0;
    ValveSpool _spool;
    FlowRoot _flowRoot;
};

} // namespace koppla::tlm
