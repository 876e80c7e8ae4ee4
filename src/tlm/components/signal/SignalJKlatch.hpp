#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// JK latch: Qstate is set by setCond, reset by resetCond and toggles when both are high
// (docs/components/SignalJKlatch.md).
class SignalJKlatch final : public ComponentOf<SignalJKlatch, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalJKlatch";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _set, _reset;
    SignalOut _q, _notQ;
    double _state = 0.0;
};

} // namespace koppla::tlm
