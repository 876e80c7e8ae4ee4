#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Exponential: out = exp(in) (docs/components/SignalExp.md).
class SignalExp final : public ComponentOf<SignalExp, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalExp";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out;
};

} // namespace koppla::tlm
