#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// First-order filter k (1 + s/omega_num)/(1 + s/omega_den), output limited
// (docs/components/SignalFirstOrderFilter.md).
class SignalFirstOrderFilter final : public ComponentOf<SignalFirstOrderFilter, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalFirstOrderFilter";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out;
    double _k = 1.0, _omegaNum = 1e10, _omegaDen = 1000.0, _yMin = -kHuge, _yMax = kHuge;
    FirstOrderTransferFunction _filter;
};

} // namespace koppla::tlm
