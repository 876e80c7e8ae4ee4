#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Hydraulic node sensor: p, q, c and Zc of the node (docs/components/HydraulicNodeSensor.md).
class HydraulicNodeSensor final : public ComponentOf<HydraulicNodeSensor, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "HydraulicNodeSensor";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1;
    SignalOut _p, _q, _c, _Zc;
};

} // namespace koppla::tlm
