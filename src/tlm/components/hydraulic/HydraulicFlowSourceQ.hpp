#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Flow source of Q type: q = q_set, p = max(c + Zc q, 0)
// (docs/components/HydraulicFlowSourceQ.md).
class HydraulicFlowSourceQ final : public ComponentOf<HydraulicFlowSourceQ, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicFlowSourceQ";
    void initialize() override { step(_startTime); }
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1;
    SignalIn _q;
};

} // namespace koppla::tlm
