#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Fixed-displacement motor with its load inertia integrated, Q-type, Hopsan's generated equations
// (docs/components/HydraulicMotorJload.md).
class HydraulicMotorJload final : public ComponentOf<HydraulicMotorJload, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicMotorJload";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    void updateDelayed();

    HydraulicNode _p1, _p2;
    RotationalNode _pm;
    SignalIn _Dm, _Cim, _Bm, _Jm;
    double _D = 0.0, _Ci = 0.0, _B = 0.0, _J = 0.0; // read once in initialize(), as Hopsan
    // Hopsan's generated state: the previous solution (the Newton start) and the delayed parts
    // of the trapezoidal integrals (angle: from one and two steps back; speed: from one).
    double _theta = 0.0, _w = 0.0, _q2 = 0.0, _pr1 = 0.0, _pr2 = 0.0, _T = 0.0, _Je = 0.0;
    double _d11 = 0.0, _d12Newest = 0.0, _d12 = 0.0, _d21 = 0.0;
};

} // namespace koppla::tlm
