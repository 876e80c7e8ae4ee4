#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Orifice with a flow law from laminar to turbulent (geometry, viscosity), Q-type, Hopsan's
// generated equations (docs/components/HydraulicOrificeG.md).
class HydraulicOrificeG final : public ComponentOf<HydraulicOrificeG, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicOrificeG";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2;
    SignalIn _rho, _visc, _Ao, _dh, _lo, _Cdt, _del, _sf;
    SignalOut _Ro, _DRL, _Cd;
    double _q2 = 0.0, _pr1 = 0.0, _pr2 = 0.0; // the previous solution: the Newton start
};

} // namespace koppla::tlm
