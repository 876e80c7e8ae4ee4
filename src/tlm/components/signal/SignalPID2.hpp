#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// PID controller on the control error with anti-windup by back-calculation (tracking time Tt)
// and output limits (docs/components/SignalPID2.md).
class SignalPID2 final : public ComponentOf<SignalPID2, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalPID2";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _e, _de;
    SignalOut _u;
    double _K = 1.0, _Ti = 1.0, _Tt = 1.0, _Td = 0.0;
    double _Umin = -1e100, _Umax = 1e100, _Uoutmin = -1e100, _Uoutmax = 1e100;
    double _integral = 0.0, _lastError = 0.0;
    bool _useDeInput = false;
};

} // namespace koppla::tlm
