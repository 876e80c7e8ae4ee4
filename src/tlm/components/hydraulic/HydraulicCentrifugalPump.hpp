#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Centrifugal pump at a given speed (Euler's pump equation with a flow loss), Q-type, Hopsan's
// generated equations (docs/components/HydraulicCentrifugalPump.md).
class HydraulicCentrifugalPump final : public ComponentOf<HydraulicCentrifugalPump, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicCentrifugalPump";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2;
    SignalIn _omegap, _kl, _b, _d, _beta2, _Ap, _rho, _Kcp, _Bp;
    SignalOut _q2e, _torp, _Pin, _Pout;
    double _q2 = 0.0, _tor = 0.0, _pr1 = 0.0, _pr2 = 0.0; // the previous solution: the Newton start
};

} // namespace koppla::tlm
