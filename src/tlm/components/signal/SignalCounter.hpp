#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Counts the rising and/or falling flanks of a boolean input
// (docs/components/SignalCounter.md).
class SignalCounter final : public ComponentOf<SignalCounter, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalCounter";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out;
    bool _rising = true, _falling = true, _previous = false;
};

} // namespace koppla::tlm
