#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// A self-locking worm drive: an inertia on P2 driven through the ratio omega from P1, only
// ever forwards (docs/components/MechanicWormDrive.md).
class MechanicWormDrive final : public ComponentOf<MechanicWormDrive, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicWormDrive";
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
