#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Double-acting piston with a spring-loaded mass and dry friction, Q-type, Hopsan's generated
// equations (docs/components/HydraulicPistonMkload.md).
class HydraulicPistonMkload final : public ComponentOf<HydraulicPistonMkload, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPistonMkload";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    void updateDelayed();

    HydraulicNode _p1, _p2;
    MechanicNode _pm;
    SignalIn _A1, _A2, _SL, _Cip, _bp, _mL, _bL, _kL, _fc, _bfc, _xmin, _xmax;
    // Hopsan's generated state: the previous solution (the Newton start) and the delayed parts of
    // the trapezoidal integrators (x: from one and two steps back; v: from one step back).
    double _x = 0.0, _v = 0.0, _q1 = 0.0, _q2 = 0.0, _pr1 = 0.0, _pr2 = 0.0, _f = 0.0, _me = 0.0;
    double _d11 = 0.0, _d12Newest = 0.0, _d12 = 0.0, _d21 = 0.0;
};

} // namespace koppla::tlm
