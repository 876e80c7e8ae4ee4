#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/PressureValveKernels.hpp"
#include "tlm/numerics/Hydraulics.hpp"

namespace koppla::tlm {

// Over-centre valve: opened by the load pressure p1 plus a_ratio times the control pressure
// against p_ref, with spring and flow-force stiffness, hysteresis and a first-order lag
// (docs/components/HydraulicOverCenterValve.md).
class HydraulicOverCenterValve final : public ComponentOf<HydraulicOverCenterValve, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicOverCenterValve";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2, _control;
    SignalIn _pRef, _pH, _aRatio;
    SignalOut _xv;
    double _tao = 0.01, _kcs = 1e-8, _kcf = 1e-8, _qNom = 0.001, _pNom = 7e6;
    double _Cs = 0.0, _Cf = 0.0; // derived in initialize()
    double _x0Prev = 0.0;
    ValveOpeningLag _spool;
};

} // namespace koppla::tlm
