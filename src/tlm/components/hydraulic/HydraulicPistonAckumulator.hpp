#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Piston accumulator: a piston with mass and friction between the oil and a polytropic gas
// volume, Q-type, Hopsan's generated equations (docs/components/HydraulicPistonAckumulator.md).
class HydraulicPistonAckumulator final : public ComponentOf<HydraulicPistonAckumulator, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPistonAckumulator";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    void updateDelayed(double Ap, double Bp, double ML);

    HydraulicNode _p1;
    SignalIn _Ap, _SL, _Bp, _ML, _kappa, _p0;
    SignalOut _Va, _pa, _xmp, _vmp;
    // Hopsan's generated state: the previous solution (the Newton start) and the delayed parts
    // of the trapezoidal integrators (x: from one and two steps back; v: from one step back).
    double _x = 0.0, _v = 0.0, _q1 = 0.0, _pGas = 0.0, _pr1 = 0.0;
    double _d11 = 0.0, _d12Newest = 0.0, _d12 = 0.0, _d21 = 0.0;
};

} // namespace koppla::tlm
