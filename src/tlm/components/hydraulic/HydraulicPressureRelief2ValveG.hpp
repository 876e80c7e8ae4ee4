#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Pressure relief valve with a second-order spool (mass, damping, spring, flow force) and a
// turbulent orifice with a laminar region, solved by Newton iterations as Hopsan's generated
// component (docs/components/HydraulicPressureRelief2ValveG.md).
class HydraulicPressureRelief2ValveG final
    : public ComponentOf<HydraulicPressureRelief2ValveG, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPressureRelief2ValveG";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    // The parts of the spool's trapezoidal integrators that later steps take from this one.
    struct Parts {
        double d11, d12, d21;
    };
    Parts delayedParts(double ke) const;

    HydraulicNode _p1, _p2;
    SignalIn _pref, _rhoIn, _viscIn, _DvIn, _BvIn, _MvIn, _XvmaxIn, _CqIn, _phiIn, _ksIn, _p0In;
    SignalOut _xvOut, _dxvOut;
    // Parameters as read at the start (Hopsan reads them once).
    double _rho = 0.0, _Bv = 0.0, _Mv = 0.0, _Xvmax = 0.0, _Cq = 0.0, _phi = 0.0, _ks = 0.0;
    double _p0 = 0.0, _Av = 0.0, _w = 0.0;
    // Newton state (the previous step's solution) and the delayed parts; the position's second
    // part reaches two steps back.
    double _xv = 0.0, _dxv = 0.0, _q2 = 0.0, _pr1 = 0.0, _pr2 = 0.0;
    double _d11 = 0.0, _d12 = 0.0, _d12Newest = 0.0, _d21 = 0.0;
};

} // namespace koppla::tlm
