#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// A ball screw of lead L with forward and reverse efficiencies between a nut (translational P1)
// and a screw with inertia (rotational P2) (docs/components/MechanicBallScrew.md).
class MechanicBallScrew final : public ComponentOf<MechanicBallScrew, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicBallScrew";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicNode _p1;
    RotationalNode _p2;
    SignalIn _L, _ny, _ny2, _J, _B;
    double _k = 0.0;
    SecondOrderTransferFunction _filterW; // w2 = s u / (J s^2 + b s + k)
    Integrator _angle;                    // a2 = integral of w2
};

} // namespace koppla::tlm
