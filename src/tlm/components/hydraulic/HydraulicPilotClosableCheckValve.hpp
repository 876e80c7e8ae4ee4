#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Check valve that a pilot pressure holds closed: open when c1 > c2 + c_pilot
// (docs/components/HydraulicPilotClosableCheckValve.md).
class HydraulicPilotClosableCheckValve final
    : public ComponentOf<HydraulicPilotClosableCheckValve, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPilotClosableCheckValve";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2, _pilot;
    SignalOut _x;
    double _Ks = 5e-7;
};

} // namespace koppla::tlm
