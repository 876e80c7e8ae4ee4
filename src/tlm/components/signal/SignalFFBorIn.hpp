#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// FFBD OR split: a rising flank on in0 pulses out0, or out1 while divert is true
// (docs/components/SignalFFBorIn.md).
class SignalFFBorIn final : public ComponentOf<SignalFFBorIn, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalFFBorIn";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in0, _divert;
    SignalOut _state, _out0, _out1;
    double _oldState = 0.0, _oldIn0 = 0.0, _oldOut0 = 0.0, _oldOut1 = 0.0;
};

} // namespace koppla::tlm
