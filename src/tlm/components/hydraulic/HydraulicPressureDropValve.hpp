#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/PressureValveKernels.hpp"
#include "tlm/numerics/Hydraulics.hpp"

namespace koppla::tlm {

// Pressure drop valve: opens as the pressure drop p1 - p2 exceeds p_ref, with spring and flow-force
// stiffness, hysteresis and a first-order lag (docs/components/HydraulicPressureDropValve.md).
class HydraulicPressureDropValve final : public ComponentOf<HydraulicPressureDropValve, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPressureDropValve";
    // Nominal pressure drop at which q_nom is given (Hopsan's fixed 70 bar).
    static constexpr double kPnom = 7e6;

    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2;
    SignalIn _pRef, _pH;
    SignalOut _xv;
    double _tao = 0.01, _kcs = 1e-8, _kcf = 1e-8, _qNom = 0.001;
    double _Cs = 0.0, _Cf = 0.0; // derived in initialize()
    double _x0Prev = 0.0;
    ValveOpeningLag _spool;
};

} // namespace koppla::tlm
