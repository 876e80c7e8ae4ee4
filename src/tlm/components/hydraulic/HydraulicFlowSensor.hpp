#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Flow sensor: out = q of the node it reads (docs/components/HydraulicFlowSensor.md).
class HydraulicFlowSensor final : public ComponentOf<HydraulicFlowSensor, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "HydraulicFlowSensor";
    void initialize() override { step(_startTime); }
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1;
    SignalOut _out;
};

} // namespace koppla::tlm
