#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// Second-order high-pass filter (s^2/w^2)/(s^2/w^2 + 2 delta s/w + 1), output limited
// (docs/components/SignalHP2Filter.md).
class SignalHP2Filter final : public ComponentOf<SignalHP2Filter, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalHP2Filter";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out;
    double _omega = 1000.0, _delta = 1.0, _yMin = -kHuge, _yMax = kHuge;
    SecondOrderTransferFunction _filter;
};

} // namespace koppla::tlm
