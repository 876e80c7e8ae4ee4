#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/ValveSpool.hpp"
#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// Closed-centre 3/3 directional valve: 2nd-order spool dynamics and two turbulent metering
// edges P-A and A-T with individual overlaps (docs/components/Hydraulic33Valve.md).
class Hydraulic33Valve final : public ComponentOf<Hydraulic33Valve, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "Hydraulic33Valve";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _pp, _pt, _pa;
    SignalIn _in, _Cq, _rho, _d, _fPA, _fAT, _xvMax, _xPA, _xAT;
    SignalOut _xv;
    double _omegaH = 100.0, _deltaH = 1.0;
    ValveSpool _spool;
    FlowRoot _flowRoot;
};

} // namespace koppla::tlm
