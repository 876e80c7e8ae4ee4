#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Set-reset latch: Qstate becomes 1 on setCond, 0 on resetCond (reset wins when both are high)
// and holds otherwise; notQstate = 1 - Qstate. The state starts from the start value of Qstate.
class SignalSRlatch final : public ComponentOf<SignalSRlatch, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalSRlatch";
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
