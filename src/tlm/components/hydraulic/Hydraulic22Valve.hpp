#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/ValveSpool.hpp"
#include "tlm/numerics/Hydraulics.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// 2/2 valve: 2nd-order spool dynamics on [0, x_vmax] and one turbulent metering edge P-A
// (docs/components/Hydraulic22Valve.md).
class Hydraulic22Valve final : public ComponentOf<Hydraulic22Valve, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "Hydraulic22Valve";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _pp, _pa;
    SignalIn _in, _Cq, _rho, _d, _f, _xvMax;
    SignalOut _xv;
    double _omegaH = 100.0, _deltaH = 1.0;
    ValveSpool _spool;
    FlowRoot _flowRoot;
};

} // namespace koppla::tlm
