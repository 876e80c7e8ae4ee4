#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Hydraulic Q-type source: pressure and flow from signals (docs/components/HydraulicQSource.md).
class HydraulicQSource final : public ComponentOf<HydraulicQSource, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicQSource";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1;
    SignalIn _p, _q;
};

} // namespace koppla::tlm
