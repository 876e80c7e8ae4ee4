#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// FFBD loop entry: a rising flank on in0 or on the loop's feedback in1 gives one exiting pulse
// (docs/components/SignalFFBloopIn.md).
class SignalFFBloopIn final : public ComponentOf<SignalFFBloopIn, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalFFBloopIn";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in0, _in1;
    SignalOut _state, _exiting;
    double _oldIn0 = 0.0, _oldIn1 = 0.0, _oldExiting = 0.0;
    double _oldState0 = 0.0, _oldState1 = 0.0;
};

} // namespace koppla::tlm
