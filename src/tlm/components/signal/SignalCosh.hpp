#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Hyperbolic cosine: out = cosh(in) (docs/components/SignalCosh.md).
class SignalCosh final : public ComponentOf<SignalCosh, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalCosh";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out;
};

} // namespace koppla::tlm
