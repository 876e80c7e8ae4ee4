#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Electric node sensor: u, i, c and Zc of the node (docs/components/ElectricNodeSensor.md).
class ElectricNodeSensor final : public ComponentOf<ElectricNodeSensor, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "ElectricNodeSensor";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    ElectricNode _p1;
    SignalOut _u, _i, _c, _Zc;
};

} // namespace koppla::tlm
