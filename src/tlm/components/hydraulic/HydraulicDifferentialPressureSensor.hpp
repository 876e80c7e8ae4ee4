#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Differential pressure sensor: out = p1 - p2
// (docs/components/HydraulicDifferentialPressureSensor.md).
class HydraulicDifferentialPressureSensor final
    : public ComponentOf<HydraulicDifferentialPressureSensor, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "HydraulicDifferentialPressureSensor";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2;
    SignalOut _out;
};

} // namespace koppla::tlm
