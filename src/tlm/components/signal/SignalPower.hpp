#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Power: out = |in|^x (Hopsan takes the magnitude of the base) (docs/components/SignalPower.md).
class SignalPower final : public ComponentOf<SignalPower, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalPower";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in, _x;
    SignalOut _out;
};

} // namespace koppla::tlm
