#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Velocity sensor: out = v of the mechanic node it reads (docs/components/MechanicSpeedSensor.md).
class MechanicSpeedSensor final : public ComponentOf<MechanicSpeedSensor, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "MechanicSpeedSensor";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicNode _p1;
    SignalOut _out;
};

} // namespace koppla::tlm
