#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/electric/ElectricMotorKernel.hpp"

namespace koppla::tlm {

// DC motor with its inertia, Q-type (Hopsan's generated equations)
// (docs/components/ElectricMotor.md).
class ElectricMotor final : public ComponentOf<ElectricMotor, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "ElectricMotor";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    ElectricNode _p1, _p2;
    RotationalNode _pm;
    SignalIn _Ke, _Ra, _Tm0, _wc, _Bm, _Jm;
    SignalOut _tormg, _Pin, _Pout;
    ElectricMotorParameters _k; // read once in initialize(), as Hopsan
    ElectricMotorKernel _motor;
};

} // namespace koppla::tlm
