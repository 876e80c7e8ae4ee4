#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// Transfer function (a_1 s + a_0)/(b_1 s + b_0), bilinear
// (docs/components/SignalFirstOrderTransferFunction.md).
class SignalFirstOrderTransferFunction final
    : public ComponentOf<SignalFirstOrderTransferFunction, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalFirstOrderTransferFunction";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out;
    double _num[2] = {1.0, 1.0}, _den[2] = {1.0, 1.0}; // [0]: s^0, [1]: s^1
    FirstOrderTransferFunction _filter;
};

} // namespace koppla::tlm
