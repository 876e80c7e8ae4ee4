#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Sine: out = sin(in) (docs/components/SignalSin.md).
class SignalSin final : public ComponentOf<SignalSin, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalSin";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out;
};

} // namespace koppla::tlm
