#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Selector: out = in1 if route < limit, else in2 (docs/components/SignalDualRoute.md).
class SignalDualRoute final : public ComponentOf<SignalDualRoute, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalDualRoute";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in1, _in2, _route;
    SignalOut _out;
    double _limit = 0.5;
};

} // namespace koppla::tlm
