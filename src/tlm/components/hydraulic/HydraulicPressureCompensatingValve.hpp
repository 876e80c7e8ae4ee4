#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/PressureValveKernels.hpp"
#include "tlm/numerics/Hydraulics.hpp"

namespace koppla::tlm {

// Pressure compensating 2/2 valve, open in neutral: the pilot pressures p_open - p_close against
// p_ref close it, with spring and flow-force stiffness, hysteresis and a first-order lag
// (docs/components/HydraulicPressureCompensatingValve.md).
class HydraulicPressureCompensatingValve final
    : public ComponentOf<HydraulicPressureCompensatingValve, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPressureCompensatingValve";
    // Nominal pressure drop at which q_nom is given (Hopsan's fixed 70 bar).
    static constexpr double kPnom = 7e6;

    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2, _open, _close;
    SignalIn _pRef, _pH;
    SignalOut _xv;
    double _tao = 0.01, _kcs = 1e-8, _kcf = 1e-8, _qNom = 0.001;
    double _Cs = 0.0, _Cf = 0.0, _x0Max = 0.0; // derived in initialize()
    double _x0Prev = 0.0;
    ValveOpeningLag _spool;
};

} // namespace koppla::tlm
