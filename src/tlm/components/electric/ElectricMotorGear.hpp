#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/electric/ElectricMotorKernel.hpp"

namespace koppla::tlm {

// DC motor with a gearbox and load inertia, Q-type (Hopsan's generated equations)
// (docs/components/ElectricMotorGear.md).
class ElectricMotorGear final : public ComponentOf<ElectricMotorGear, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "ElectricMotorGear";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    ElectricNode _p1, _p2;
    RotationalNode _pm;
    SignalIn _gearRatio, _Ke, _Ra, _Tm0, _wc, _Bm, _Jm, _BL, _JL, _myfric;
    SignalOut _wm, _tormg, _Pin, _Pout;
    ElectricMotorParameters _k; // read once in initialize(), as Hopsan (gearRatio every step)
    ElectricMotorKernel _motor;
};

} // namespace koppla::tlm
