#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Backlash (play) of width y_h: out follows in only when in moves more than y_h/2 away
// (docs/components/SignalHysteresis.md).
class SignalHysteresis final : public ComponentOf<SignalHysteresis, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalHysteresis";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in, _width;
    SignalOut _out;
    double _previous = 0.0;
};

} // namespace koppla::tlm
