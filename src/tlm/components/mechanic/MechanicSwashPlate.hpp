#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// A swash plate turned at a given speed that strokes the pistons on its multiport P1 and reports
// the torque they need (Hopsan's MechanicSwashPlate, Hydraulic/MachineParts)
// (docs/components/MechanicSwashPlate.md).
class MechanicSwashPlate final : public ComponentOf<MechanicSwashPlate, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicSwashPlate";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicMultiNode _p1;
    SignalIn _r, _offset, _angle, _movement;
    SignalOut _torque;
    Integrator _a1; // the plate's rotation angle, from 0
    double _startX = 0.0;
};

} // namespace koppla::tlm
