#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Check valve with an orifice across it: turbulent flow K_s forward, K_r backward
// (docs/components/HydraulicCheckValveWithOrifice.md).
class HydraulicCheckValveWithOrifice final
    : public ComponentOf<HydraulicCheckValveWithOrifice, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicCheckValveWithOrifice";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2;
    SignalIn _Ks, _Kr;
};

} // namespace koppla::tlm
