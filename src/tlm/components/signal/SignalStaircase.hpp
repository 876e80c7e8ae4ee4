#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Staircase: out = H_step floor((t - T_start)/W_step), steps centred on the sample times
// (docs/components/SignalStaircase.md).
class SignalStaircase final : public ComponentOf<SignalStaircase, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalStaircase";
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _tStart, _hStep, _wStep;
    SignalOut _out;
};

} // namespace koppla::tlm
