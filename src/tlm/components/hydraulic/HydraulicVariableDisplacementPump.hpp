#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Pump with variable displacement eps D_p and laminar leakage, P1 inlet, P2 outlet
// (docs/components/HydraulicVariableDisplacementPump.md).
class HydraulicVariableDisplacementPump final
    : public ComponentOf<HydraulicVariableDisplacementPump, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicVariableDisplacementPump";
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2;
    SignalIn _eps, _omega, _D, _Kcp;
    SignalOut _angle;
};

} // namespace koppla::tlm
