#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Pressure source of Q type: p = p_set, q = (p_set - c)/Zc
// (docs/components/HydraulicPressureSourceQ.md).
class HydraulicPressureSourceQ final : public ComponentOf<HydraulicPressureSourceQ, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPressureSourceQ";
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    [[noreturn]] void failZeroImpedance() const;
    HydraulicNode _p1;
    SignalIn _p;
};

} // namespace koppla::tlm
