#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Hydraulic power sensor: out = p q (docs/components/HydraulicPowerSensor.md).
class HydraulicPowerSensor final : public ComponentOf<HydraulicPowerSensor, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPowerSensor";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1;
    SignalOut _out;
};

} // namespace koppla::tlm
