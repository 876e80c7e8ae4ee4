#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Pressure-controlled variable pump (outlet held at the pilot pressure plus pdif), Q-type,
// Hopsan's generated equations (docs/components/HydraulicPressureControlledPumpG.md).
class HydraulicPressureControlledPumpG final
    : public ComponentOf<HydraulicPressureControlledPumpG, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPressureControlledPumpG";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    // The regulator's speed- and pressure-scaled data of a step (from the previous p2).
    struct Scaled {
        double qmine, qmaxe, dqmin, dqmax, Lpe, Rpe, wp1e;
    };
    Scaled scaled() const;
    void updateDelayed(const Scaled& k, double pdif);

    HydraulicNode _p1, _p2, _p3;
    SignalIn _pdif, _speed, _rho, _qmin, _Dp, _epsmin, _Lp, _Rp, _wp1, _Kcp, _tauv, _Tp, _Tm;
    SignalIn _pnom, _speednom;
    SignalOut _qp, _dqp, _eps;
    // Hopsan's generated state: the previous solution (the Newton start), the pilot pressure and
    // the delayed parts of the regulator's integrals (dqp from one and two steps back).
    double _dq = 0.0, _q = 0.0, _q2 = 0.0, _pr1 = 0.0, _pr2 = 0.0, _pr3 = 0.0, _q1 = 0.0;
    double _d11 = 0.0, _d12Newest = 0.0, _d12 = 0.0, _d21 = 0.0;
};

} // namespace koppla::tlm
