#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// Pressure relief valve: steady-state characteristic from spring (k_cs) and flow forces (k_cf),
// hysteresis, first-order spool dynamics and a turbulent orifice
// (docs/components/HydraulicPressureReliefValve.md).
class HydraulicPressureReliefValve final
    : public ComponentOf<HydraulicPressureReliefValve, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPressureReliefValve";
    // Nominal pressure drop at which q_nom is given (Hopsan's fixed 70 bar).
    static constexpr double kPnom = 7e6;

    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2;
    SignalIn _pMax, _tao, _pH;
    SignalOut _xv;
    double _kcs = 1e-8, _kcf = 1e-8, _qNom = 0.001;
    double _Cs = 0.0, _Cf = 0.0, _x0Max = 0.0; // derived in initialize()
    double _x0Prev = 0.0;                      // flow coefficient of the previous step
    FirstOrderTransferFunction _spool;
};

} // namespace koppla::tlm
