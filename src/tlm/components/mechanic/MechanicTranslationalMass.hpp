#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// A translational mass with viscous friction, a spring to ground and end stops on P2's position
// (docs/components/MechanicTranslationalMass.md). The TLM impedances act as extra damping:
// m v2' + (B + Zc1 + Zc2) v2 + k x2 = c1 - c2.
class MechanicTranslationalMass final : public ComponentOf<MechanicTranslationalMass, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicTranslationalMass";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    void setDamping(double k, double damping);
    void stopAt(double x2, double u);

    MechanicNode _p1, _p2;
    SignalIn _B, _k, _xMin, _xMax;
    double _m = 100.0;

    SecondOrderTransferFunction _filterX; // x2 = u / (m s^2 + b s + k)
    FirstOrderTransferFunction _filterV;  // v2 = (u - k x2) / (m s + b)
    double _length = 0.0;                 // x1 + x2, fixed by the start positions
};

} // namespace koppla::tlm
