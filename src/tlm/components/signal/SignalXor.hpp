#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Exclusive or: out = 1 if exactly one of in1, in2 is true (> 0.5)
// (docs/components/SignalXor.md).
class SignalXor final : public ComponentOf<SignalXor, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalXor";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in1, _in2;
    SignalOut _out;
};

} // namespace koppla::tlm
