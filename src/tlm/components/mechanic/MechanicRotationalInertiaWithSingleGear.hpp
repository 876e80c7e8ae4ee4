#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// A rotational inertia on P2 meshing with a single gear on P1: the gear reverses the direction,
// w1 = omega w2 (docs/components/MechanicRotationalInertiaWithSingleGear.md).
class MechanicRotationalInertiaWithSingleGear final
    : public ComponentOf<MechanicRotationalInertiaWithSingleGear, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicRotationalInertiaWithSingleGear";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    RotationalNode _p1, _p2;
    SignalIn _omega, _B;
    double _J = 0.1;
    SecondOrderTransferFunction _filterA; // a2 = u / (J s^2 + b s)
    FirstOrderTransferFunction _filterW;  // w2 = u / (J s + b)
};

} // namespace koppla::tlm
