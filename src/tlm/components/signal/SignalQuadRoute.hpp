#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Selector: out = in1, in2, in3 or in4 by route against limit12, limit23, limit34
// (docs/components/SignalQuadRoute.md).
class SignalQuadRoute final : public ComponentOf<SignalQuadRoute, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalQuadRoute";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in1, _in2, _in3, _in4, _route;
    SignalOut _out;
    double _limit12 = 0.5, _limit23 = 1.5, _limit34 = 2.5;
};

} // namespace koppla::tlm
