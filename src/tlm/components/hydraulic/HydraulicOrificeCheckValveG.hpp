#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Orifice with a check valve in parallel: an orifice of area Ao for flow Pc -> Pp, a back valve
// of area Ab for flow Pp -> Pc, each with a laminar-turbulent flow coefficient, solved by Newton
// iterations as Hopsan's generated component (docs/components/HydraulicOrificeCheckValveG.md).
class HydraulicOrificeCheckValveG final : public ComponentOf<HydraulicOrificeCheckValveG, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicOrificeCheckValveG";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _pp, _pc;
    SignalIn _Ao, _dh, _lo, _rho, _visc, _Cdt, _del, _Ab, _dhb;
    SignalOut _Ro, _DRL, _Cd;
    // Newton state: the solution of the previous step.
    double _qp = 0.0, _prp = 0.0, _prc = 0.0;
};

} // namespace koppla::tlm
