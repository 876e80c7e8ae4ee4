#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Function flow block (FFBD) step: set by a rising flank of set, left on a flank of exit, exitb
// or leave; exiting pulses when an active step is left through exit
// (docs/components/SignalFFB.md).
class SignalFFB final : public ComponentOf<SignalFFB, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalFFB";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _set, _exit, _exitb, _leave;
    SignalOut _state, _exiting, _exitingb;
    double _oldState = 0.0, _oldSet = 0.0, _oldExit = 0.0, _oldLeave = 0.0;
};

} // namespace koppla::tlm
