#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/Hydraulics.hpp"

namespace koppla::tlm {

// Turbulent orifice q = Cq A sqrt(2 dp/rho), solved in TLM form with cavitation
// (docs/components/HydraulicTurbulentOrifice.md).
class HydraulicTurbulentOrifice final : public ComponentOf<HydraulicTurbulentOrifice, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicTurbulentOrifice";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2;
    SignalIn _A, _Cq, _rho;
    FlowRoot _flowRoot;
};

} // namespace koppla::tlm
