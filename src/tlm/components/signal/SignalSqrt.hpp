#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Square root: out = sqrt(in); in < 0 gives out = 0 and error = 1 (docs/components/SignalSqrt.md).
class SignalSqrt final : public ComponentOf<SignalSqrt, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalSqrt";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out, _error;
};

} // namespace koppla::tlm
