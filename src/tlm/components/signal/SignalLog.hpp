#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Natural logarithm: out = log(in); in <= 0 gives out = 0 and error = 1
// (docs/components/SignalLog.md).
class SignalLog final : public ComponentOf<SignalLog, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalLog";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out, _error;
};

} // namespace koppla::tlm
