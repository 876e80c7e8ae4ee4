#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// FFBD AND split: a rising flank on in0 gives one pulse on state, out0 and out1
// (docs/components/SignalFFBandIn.md).
class SignalFFBandIn final : public ComponentOf<SignalFFBandIn, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalFFBandIn";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in0;
    SignalOut _state, _out0, _out1;
    double _oldState = 0.0, _oldIn0 = 0.0, _oldOut0 = 0.0;
};

} // namespace koppla::tlm
