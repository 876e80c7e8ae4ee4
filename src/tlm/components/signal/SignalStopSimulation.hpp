#pragma once
#include "tlm/Component.hpp"

#include <string>

namespace koppla::tlm {

// Ends the simulation after the step in which its input is true (> 0.5)
// (docs/components/SignalStopSimulation.md).
class SignalStopSimulation final : public ComponentOf<SignalStopSimulation, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalStopSimulation";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    std::string _message, _reason;
};

} // namespace koppla::tlm
