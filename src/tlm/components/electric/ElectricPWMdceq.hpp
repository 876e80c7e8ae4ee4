#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Averaged PWM DC/DC converter (an ideal transformer of ratio tfac with an on/off loss
// resistance), Q-type, Hopsan's generated equations (docs/components/ElectricPWMdceq.md).
class ElectricPWMdceq final : public ComponentOf<ElectricPWMdceq, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "ElectricPWMdceq";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    ElectricNode _p1, _p2;
    SignalIn _tfac, _resist0, _resist1, _umin, _umax;
    SignalOut _uel10;
    // Read once in initialize(), as Hopsan (only tfac is read every step).
    double _R0 = 0.0, _R1 = 0.0, _uminc = 0.0, _umaxc = 0.0;
    // The previous solution: the Newton start.
    double _u2 = 0.0, _u10 = 0.0, _i1 = 0.0, _u1 = 0.0, _i2 = 0.0;
};

} // namespace koppla::tlm
