#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Counterbalance valve: the load pressure p1 plus kappa times the pilot pressure p3 open P1-P2
// against the spring, with spool damping and flow forces and a turbulent orifice with a laminar
// region, solved by Newton iterations as Hopsan's generated component
// (docs/components/HydraulicCounterBalanceValveG.md).
class HydraulicCounterBalanceValveG final
    : public ComponentOf<HydraulicCounterBalanceValveG, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicCounterBalanceValveG";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    double delayedPart() const;

    HydraulicNode _p1, _p2, _p3;
    SignalIn _pref, _rhoIn, _viscIn, _DvIn, _fracIn, _kappaIn, _BvIn, _XvmaxIn, _CqIn, _phiIn,
        _ksIn, _p0In;
    SignalOut _xvOut;
    // Parameters as read at the start (Hopsan reads them once).
    double _rho = 0.0, _kappa = 0.0, _Bv = 0.0, _Xvmax = 0.0, _Cq = 0.0, _phi = 0.0, _ks = 0.0,
           _p0 = 0.0;
    double _Av = 0.0, _w = 0.0;
    // Newton state: the solution of the previous step, and the spool integrator's delayed part.
    double _xv = 0.0, _q2 = 0.0, _pr1 = 0.0, _pr2 = 0.0, _pr3 = 0.0, _delayed = 0.0;
};

} // namespace koppla::tlm
