#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Centrifugal pump with its shaft inertia, driven through a rotational port, Q-type, Hopsan's
// generated equations (docs/components/HydraulicCentrifugalPumpJ.md).
class HydraulicCentrifugalPumpJ final : public ComponentOf<HydraulicCentrifugalPumpJ, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicCentrifugalPumpJ";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    void updateDelayed();

    HydraulicNode _p1, _p2;
    RotationalNode _pm;
    SignalIn _kl, _b, _d, _beta2, _Ap, _rho, _Kcp, _Bp, _Jp;
    SignalOut _q2e, _Pin, _Pout;
    // The previous solution (the Newton start), the corrected flow q2 and the speed integral's
    // delayed part.
    double _qe = 0.0, _w = 0.0, _pr1 = 0.0, _pr2 = 0.0, _T = 0.0, _q2 = 0.0, _theta = 0.0;
    double _Je = 0.0, _delayed = 0.0;
};

} // namespace koppla::tlm
