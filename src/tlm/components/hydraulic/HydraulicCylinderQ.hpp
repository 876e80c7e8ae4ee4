#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// Q-type cylinder with its load mass: chamber capacitances neglected, the piston integrated with
// a per-step denominator that holds the connected impedances; end stops at 0 and s_l
// (docs/components/HydraulicCylinderQ.md).
class HydraulicCylinderQ final : public ComponentOf<HydraulicCylinderQ, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicCylinderQ";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2;
    MechanicNode _p3;
    SignalIn _A1, _A2, _Bp, _Bl, _kl;
    double _mass = 0.05, _stroke = 0.01;
    double _posDen[3] = {0.0, 0.0, 0.0}; // k_l (fixed at start), damping (per step), m_l
    double _velDen[2] = {0.0, 0.0};
    SecondOrderTransferFunction _position;
    FirstOrderTransferFunction _velocity;
};

} // namespace koppla::tlm
