#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Electric linear actuator driving a link (motor, gear, screw and lever arm), with its rotational
// output port, Q-type, Hopsan's generated equations
// (docs/components/ElectricMotorGearScrewLink.md).
class ElectricMotorGearScrewLink final : public ComponentOf<ElectricMotorGearScrewLink, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "ElectricMotorGearScrewLink";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    void updateDelayed(double g);

    ElectricNode _p1, _p2;
    RotationalNode _pm;
    SignalIn _gearRatio, _Ke, _Ra, _Tm0, _wc, _Bm, _Jm, _myg, _mys, _BL, _JL, _pitch, _thetamin;
    SignalIn _thetamax, _la;
    SignalOut _wm, _tormg, _Pin, _Pout;
    // Read once in initialize(), as Hopsan (only gearRatio is read every step).
    double _ke = 0.0, _ra = 1.0, _tm0 = 0.0, _wcc = 1.0, _bm = 0.0, _jm = 1.0, _mg = 0.0;
    double _ms = 0.0, _jl = 1.0, _p = 1.0, _thMin = 0.0, _thMax = 0.0, _l = 0.0;
    // The previous solution (the Newton start) and the delayed parts of the trapezoidal
    // integrals (the angle's from one and two steps back, the speed's from one).
    double _theta = 0.0, _w = 0.0, _i2 = 0.0, _u1 = 0.0, _u2 = 0.0, _T = 0.0, _Je = 0.0;
    double _d11 = 0.0, _d12Newest = 0.0, _d12 = 0.0, _d21 = 0.0;
};

} // namespace koppla::tlm
