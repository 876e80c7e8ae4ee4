#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/PistonChambers.hpp"

namespace koppla::tlm {

// C-type piston with a constant spring force F_s on the rod (an older copy of HydraulicCylinderC:
// waves clamped at zero, no cavitation rule) (docs/components/HydraulicSpringLoadedPistonC.md).
class HydraulicSpringLoadedPistonC final
    : public ComponentOf<HydraulicSpringLoadedPistonC, Kind::C> {
public:
    static constexpr std::string_view kTypeName = "HydraulicSpringLoadedPistonC";
    // As HydraulicCylinderC::kEndStopFilterMemory (docs/components/HydraulicCylinderC.md).
    static constexpr bool kEndStopFilterMemory = true;

    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    PistonGeometry geometry() const;

    HydraulicMultiNode _p1, _p2;
    MechanicNode _p3;
    SignalIn _A1, _A2, _sl, _Fs, _V1, _V2, _Bp, _betaE, _cLeak;
    bool _useEndStops = true;
    PistonChambers _chambers{_p1, _p2, PistonChambers::Waves::ClampAtZero};
};

} // namespace koppla::tlm
