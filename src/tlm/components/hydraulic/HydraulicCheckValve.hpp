#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Check valve: a turbulent restriction q = K_s sqrt(p1 - p2) that opens for c1 > c2 and is
// closed otherwise (docs/components/HydraulicCheckValve.md).
class HydraulicCheckValve final : public ComponentOf<HydraulicCheckValve, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicCheckValve";
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2;
    SignalIn _Ks;
    SignalOut _x;
};

} // namespace koppla::tlm
