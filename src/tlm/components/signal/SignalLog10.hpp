#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Base-10 logarithm: out = log10(in); in <= 0 gives out = 0 and error = 1
// (docs/components/SignalLog10.md).
class SignalLog10 final : public ComponentOf<SignalLog10, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalLog10";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out, _error;
};

} // namespace koppla::tlm
