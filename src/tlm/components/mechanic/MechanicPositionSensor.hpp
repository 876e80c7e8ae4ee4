#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Position sensor: out = x of the mechanic node it reads
// (docs/components/MechanicPositionSensor.md).
class MechanicPositionSensor final : public ComponentOf<MechanicPositionSensor, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "MechanicPositionSensor";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicNode _p1;
    SignalOut _out;
};

} // namespace koppla::tlm
