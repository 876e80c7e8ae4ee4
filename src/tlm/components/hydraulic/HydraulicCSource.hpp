#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Hydraulic C-type source: the wave variable and impedance from signals
// (docs/components/HydraulicCSource.md).
class HydraulicCSource final : public ComponentOf<HydraulicCSource, Kind::C> {
public:
    static constexpr std::string_view kTypeName = "HydraulicCSource";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1;
    SignalIn _c, _Zc;
};

} // namespace koppla::tlm
