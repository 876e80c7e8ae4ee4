#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Round up: out = ceil(in) (docs/components/SignalCeil.md).
class SignalCeil final : public ComponentOf<SignalCeil, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalCeil";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out;
};

} // namespace koppla::tlm
