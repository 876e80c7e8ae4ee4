#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// Second-order filter k (s^2/w1^2 + 2 d1 s/w1 + 1)/(s^2/w2^2 + 2 d2 s/w2 + 1), limited
// (docs/components/SignalSecondOrderFilter.md).
class SignalSecondOrderFilter final : public ComponentOf<SignalSecondOrderFilter, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalSecondOrderFilter";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out;
    double _k = 1.0, _omega1 = 1e10, _delta1 = 1.0, _omega2 = 1000.0, _delta2 = 1.0;
    double _yMin = -kHuge, _yMax = kHuge;
    SecondOrderTransferFunction _filter;
};

} // namespace koppla::tlm
