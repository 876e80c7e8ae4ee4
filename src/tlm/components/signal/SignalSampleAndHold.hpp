#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Sample and hold: out takes in every 1/f_s seconds and holds it between
// (docs/components/SignalSampleAndHold.md).
class SignalSampleAndHold final : public ComponentOf<SignalSampleAndHold, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalSampleAndHold";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _fs, _in;
    SignalOut _out;
    double _nextSample = 0.0, _period = 0.01;
};

} // namespace koppla::tlm
