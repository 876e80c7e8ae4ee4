#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Pressure source of C type: c = p, Zc = 0 (docs/components/HydraulicPressureSourceC.md).
class HydraulicPressureSourceC final : public ComponentOf<HydraulicPressureSourceC, Kind::C> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPressureSourceC";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1;
    SignalIn _p;
};

} // namespace koppla::tlm
