#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Pressure controlled 3/3 valve: the pilot pressure p4 against pref moves a damped, spring-loaded
// spool with flow forces that connects P1 (supply) or P2 (tank) to P3, metering edges with a
// laminar region, solved by Newton iterations as Hopsan's generated component
// (docs/components/HydraulicPressureControlValve33.md).
class HydraulicPressureControlValve33 final
    : public ComponentOf<HydraulicPressureControlValve33, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPressureControlValve33";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    // Terms of the spool balance at the spool position xv and pressures p1, p2, p3.
    struct Balance {
        double den, dDen1, dDen2, dDen3; // 2 Bv + dt (ks + flow-force stiffness), its derivatives
    };
    Balance balance(double xv, double p1, double p2, double p3) const;
    double delayedPart(double p4) const;

    HydraulicNode _p1, _p2, _p3, _p4;
    SignalIn _pref, _rhoIn, _CqIn, _SdIn, _FrapIn, _FratIn, _Xap0In, _Xat0In, _plamIn, _BvIn,
        _XvminIn, _XvmaxIn, _phiIn, _ksIn;
    SignalOut _xvOut;
    // Parameters as read at the start (Hopsan reads them once).
    double _Cq = 0.0, _Sd = 0.0, _Frap = 0.0, _Frat = 0.0, _Xap0 = 0.0, _Xat0 = 0.0, _plam = 0.0;
    double _Bv = 0.0, _Xvmin = 0.0, _Xvmax = 0.0, _phi = 0.0, _ks = 0.0, _Ks = 0.0, _Av = 0.0;
    // Newton state: the solution of the previous step, and the spool integrator's delayed part.
    double _xv = 0.0, _q1 = 0.0, _q2 = 0.0, _q3 = 0.0, _q4 = 0.0, _pr1 = 0.0, _pr2 = 0.0,
           _pr3 = 0.0, _delayed = 0.0;
};

} // namespace koppla::tlm
