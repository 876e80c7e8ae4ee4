#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// FFBD OR join: a rising flank on either input gives one exiting pulse
// (docs/components/SignalFFBor.md).
class SignalFFBor final : public ComponentOf<SignalFFBor, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalFFBor";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in0, _in1;
    SignalOut _state, _exiting, _exitingb0, _exitingb1;
    double _oldIn0 = 0.0, _oldIn1 = 0.0, _oldExiting = 0.0;
    double _oldState0 = 0.0, _oldState1 = 0.0;
    double _exitingb0Start = 0.0, _exitingb1Start = 0.0;
};

} // namespace koppla::tlm
