#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// Transfer function (a_2 s^2 + a_1 s + a_0)/(b_2 s^2 + b_1 s + b_0), bilinear
// (docs/components/SignalSecondOrderTransferFunction.md).
class SignalSecondOrderTransferFunction final
    : public ComponentOf<SignalSecondOrderTransferFunction, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalSecondOrderTransferFunction";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out;
    double _num[3] = {1.0, 1.0, 1.0}, _den[3] = {1.0, 1.0, 1.0}; // [i]: s^i
    SecondOrderTransferFunction _filter;
};

} // namespace koppla::tlm
