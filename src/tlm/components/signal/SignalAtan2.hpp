#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Four-quadrant arc tangent: out = atan2(inY, inX) (docs/components/SignalAtan2.md).
class SignalAtan2 final : public ComponentOf<SignalAtan2, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalAtan2";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _inY, _inX;
    SignalOut _out;
};

} // namespace koppla::tlm
