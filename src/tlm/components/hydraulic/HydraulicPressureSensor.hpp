#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Pressure sensor: out = p of the node it reads.
class HydraulicPressureSensor final : public ComponentOf<HydraulicPressureSensor, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPressureSensor";
    void initialize() override { step(_startTime); }
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1;
    SignalOut _out;
};

} // namespace koppla::tlm
