#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Hyperbolic tangent: out = tanh(in) (docs/components/SignalTanh.md).
class SignalTanh final : public ComponentOf<SignalTanh, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalTanh";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out;
};

} // namespace koppla::tlm
