#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Arc cosine: out = acos(in), in clamped to [-1, 1] with error = 1 outside
// (docs/components/SignalAcos.md).
class SignalAcos final : public ComponentOf<SignalAcos, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalAcos";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out, _error;
};

} // namespace koppla::tlm
