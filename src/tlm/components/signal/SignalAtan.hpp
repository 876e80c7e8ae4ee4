#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Arc tangent: out = atan(in) (docs/components/SignalAtan.md).
class SignalAtan final : public ComponentOf<SignalAtan, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalAtan";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out;
};

} // namespace koppla::tlm
