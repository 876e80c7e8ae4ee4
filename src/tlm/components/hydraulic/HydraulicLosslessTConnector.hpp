#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Lossless T-connector, Q-type: one pressure at three C-type ports
// (docs/components/HydraulicLosslessTConnector.md).
class HydraulicLosslessTConnector final : public ComponentOf<HydraulicLosslessTConnector, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicLosslessTConnector";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2, _p3;
};

} // namespace koppla::tlm
