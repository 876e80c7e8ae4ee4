#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// A pinion (inertia J, damping B, spring k to ground) on the rotational port P2 driving a rack
// on the translational port P1: v1 = -omega w2 (docs/components/MechanicRackAndPinion.md).
class MechanicRackAndPinion final : public ComponentOf<MechanicRackAndPinion, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicRackAndPinion";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicNode _p1;
    RotationalNode _p2;
    SignalIn _omega, _J, _B;
    double _k = 0.0;
    SecondOrderTransferFunction _filterW; // w2 = s u / (J s^2 + b s + k)
    Integrator _angle;                    // a2 = integral of w2
};

} // namespace koppla::tlm
