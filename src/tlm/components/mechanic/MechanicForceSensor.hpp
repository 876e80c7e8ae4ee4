#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Force sensor: out = f of the mechanic node it reads (docs/components/MechanicForceSensor.md).
class MechanicForceSensor final : public ComponentOf<MechanicForceSensor, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "MechanicForceSensor";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicNode _p1;
    SignalOut _out;
};

} // namespace koppla::tlm
