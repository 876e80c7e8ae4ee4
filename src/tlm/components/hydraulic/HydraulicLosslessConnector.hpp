#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Lossless connector, Q-type: p1 = p2 between two C-type ports
// (docs/components/HydraulicLosslessConnector.md).
class HydraulicLosslessConnector final : public ComponentOf<HydraulicLosslessConnector, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicLosslessConnector";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2;
};

} // namespace koppla::tlm
