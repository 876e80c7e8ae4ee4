#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// FFBD AND join: each input's rising flank is remembered; when both are, exiting pulses once
// (docs/components/SignalFFBand.md).
class SignalFFBand final : public ComponentOf<SignalFFBand, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalFFBand";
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
