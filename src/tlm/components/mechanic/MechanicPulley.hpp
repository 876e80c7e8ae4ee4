#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// A movable pulley of mass m on P2 with the rope end on P1: P1 moves twice as far as P2 and the
// pulley feels twice the rope force (docs/components/MechanicPulley.md):
// m v2' + (B + 4 Zc1 + Zc2) v2 = 2 c1 - c2, v1 = -2 v2, x1 = -2 x2.
class MechanicPulley final : public ComponentOf<MechanicPulley, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicPulley";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicNode _p1, _p2;
    SignalIn _B;
    double _m = 1.0;
    SecondOrderTransferFunction _filterX; // x2 = u / (m s^2 + b s)
    FirstOrderTransferFunction _filterV;  // v2 = u / (m s + b)
};

} // namespace koppla::tlm
