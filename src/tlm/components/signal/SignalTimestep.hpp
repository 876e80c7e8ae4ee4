#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// The component's own time step (a subsystem's, if it runs multirate)
// (docs/components/SignalTimestep.md).
class SignalTimestep final : public ComponentOf<SignalTimestep, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalTimestep";
    void initialize() override { step(_startTime); }
    void step(double) override { _ts.set(_timestep); }

  protected:
    void configure(Configurator& c) override;

  private:
    SignalOut _ts;
};

} // namespace koppla::tlm
