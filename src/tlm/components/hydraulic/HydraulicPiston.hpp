#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// C-type piston: each chamber a TLM line between its hydraulic port and the piston, with a
// volume that follows the position (docs/components/HydraulicPiston.md).
class HydraulicPiston final : public ComponentOf<HydraulicPiston, Kind::C> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPiston";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2;
    MechanicNode _pm;
    SignalIn _A1, _A2, _V01, _V02, _SL, _betae, _alpha;
    // The filtered waves of the two lines (external and piston side of each chamber).
    double _c1 = 0.0, _c2 = 0.0, _cp1 = 0.0, _cp2 = 0.0;
};

} // namespace koppla::tlm
