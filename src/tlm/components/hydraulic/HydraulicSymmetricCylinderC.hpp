#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/PistonChambers.hpp"

namespace koppla::tlm {

// HydraulicCylinderC with one piston area A for both chambers (Hopsan derives it from the
// cylinder) (docs/components/HydraulicSymmetricCylinderC.md).
class HydraulicSymmetricCylinderC final : public ComponentOf<HydraulicSymmetricCylinderC, Kind::C> {
public:
    static constexpr std::string_view kTypeName = "HydraulicSymmetricCylinderC";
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
    SignalIn _A, _sl, _V1, _V2, _Bp, _betaE, _cLeak;
    SignalOut _qLeak;
    bool _useEndStops = true;
    PistonChambers _chambers{_p1, _p2, PistonChambers::Waves::CavitationRule};
};

} // namespace koppla::tlm
