#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Round to nearest, halves away from zero: out = round(in) (docs/components/SignalRound.md).
class SignalRound final : public ComponentOf<SignalRound, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalRound";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out;
};

} // namespace koppla::tlm
