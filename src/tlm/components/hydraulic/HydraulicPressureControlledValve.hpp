#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/PressureValveKernels.hpp"
#include "tlm/numerics/Hydraulics.hpp"

namespace koppla::tlm {

// Pressure controlled 2/2 valve, closed in neutral: the pilot pressures p_open - p_close against
// p_ref set the opening, with spring and flow-force stiffness, hysteresis and a first-order lag
// (docs/components/HydraulicPressureControlledValve.md).
class HydraulicPressureControlledValve final
    : public ComponentOf<HydraulicPressureControlledValve, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPressureControlledValve";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2, _open, _close;
    SignalIn _pRef, _pH;
    SignalOut _x0;
    double _tao = 0.01, _kcs = 1e-8, _kcf = 1e-8, _qNom = 0.001, _pNom = 7e6;
    double _Cs = 0.0, _Cf = 0.0; // derived in initialize()
    double _x0Prev = 0.0;
    ValveOpeningLag _spool;
};

} // namespace koppla::tlm
