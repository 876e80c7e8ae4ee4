#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Slit orifice with a flow law from laminar to turbulent, Q-type, Hopsan's generated equations
// (docs/components/HydraulicSlitOrifice.md).
class HydraulicSlitOrifice final : public ComponentOf<HydraulicSlitOrifice, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicSlitOrifice";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2;
    SignalIn _b, _rho, _visc, _Ao, _So, _lo, _Cd, _del, _sf;
    SignalOut _Ro, _DRL, _Cde;
    double _q2 = 0.0, _q1 = 0.0, _pr1 = 0.0, _pr2 = 0.0; // the previous solution: the Newton start
};

} // namespace koppla::tlm
