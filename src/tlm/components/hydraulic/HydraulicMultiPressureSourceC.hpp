#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Pressure source of C type with a multiport: c_i = p, Zc_i = 0 on every connection
// (docs/components/HydraulicMultiPressureSourceC.md).
class HydraulicMultiPressureSourceC final
    : public ComponentOf<HydraulicMultiPressureSourceC, Kind::C> {
public:
    static constexpr std::string_view kTypeName = "HydraulicMultiPressureSourceC";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicMultiNode _mp;
    SignalIn _p;
};

} // namespace koppla::tlm
