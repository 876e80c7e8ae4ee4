#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Pressure control valve: opened by the pilot difference p3 - p4 above pref, with spool damping,
// flow forces and a turbulent orifice with a laminar region, solved by Newton iterations as
// Hopsan's generated component (docs/components/HydraulicPressureControlValveG.md).
class HydraulicPressureControlValveG final
    : public ComponentOf<HydraulicPressureControlValveG, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPressureControlValveG";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    double delayedPart() const;

    HydraulicNode _p1, _p2, _p3, _p4;
    SignalIn _pref, _rhoIn, _viscIn, _DvIn, _fracIn, _BvIn, _XvmaxIn, _CqIn, _phiIn, _ksIn, _p0In;
    SignalOut _xvOut;
    // Parameters as read at the start (Hopsan reads them once).
    double _rho = 0.0, _Bv = 0.0, _Xvmax = 0.0, _Cq = 0.0, _phi = 0.0, _ks = 0.0, _p0 = 0.0;
    double _Av = 0.0, _w = 0.0;
    // Newton state: the solution of the previous step, the pilot pressure(s) and the spool
    // integrator's delayed part.
    double _xv = 0.0, _q2 = 0.0, _pr1 = 0.0, _pr2 = 0.0, _pr3 = 0.0, _pr4 = 0.0, _delayed = 0.0;
};

} // namespace koppla::tlm
