#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Cosine: out = cos(in) (docs/components/SignalCos.md).
class SignalCos final : public ComponentOf<SignalCos, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalCos";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out;
};

} // namespace koppla::tlm
