#pragma once
#include "tlm/Component.hpp"

#include <array>

namespace koppla::tlm {

// C-type cylinder: each chamber is a TLM junction of its external connections (multiports P1,
// P2), a piston port and a leakage port, with a volume that follows the piston position; the
// mechanical port P3 gets the chambers' force wave and impedance plus an end-stop spring-damper
// (docs/components/HydraulicCylinderC.md).
class HydraulicCylinderC final : public ComponentOf<HydraulicCylinderC, Kind::C> {
public:
    static constexpr std::string_view kTypeName = "HydraulicCylinderC";
    static constexpr double kAlpha = 0.1; // low-pass coefficient of the chamber waves
    static constexpr double kWfak = 0.1;  // stiffness factor of the volume minimum and end stops
    // The end-stop force wave is low-pass filtered with its value of the previous step (the
    // design: tlm.md §4). Hopsan keeps that value in an uninitialised local variable; its builds
    // behave as if it were 0 every step (half the spring force). false reproduces that exactly
    // (docs/components/HydraulicCylinderC.md).
    static constexpr bool kEndStopFilterMemory = true;

    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    // One chamber: its external connections and the waves of its internal ports.
    struct Chamber {
        HydraulicMultiNode* ports = nullptr;
        double ci = 0.0; // piston port
        double cl = 0.0; // leakage port
        double Zc = 0.0; // of the previous step
        bool cavitating = false;
    };
    static double chamberImpedance(std::size_t n, double betaE, double V, double dt);
    // Advances one chamber given its volume, piston inflow qi and leakage inflow ql.
    static void stepChamber(Chamber& ch, double V, double qi, double ql, double betaE, double dt);
    void endStop(double x3, double v3, double me, double sl, double& cxLim, double& ZxLim);

    HydraulicMultiNode _p1, _p2;
    MechanicNode _p3;
    SignalIn _A1, _A2, _sl, _V1, _V2, _Bp, _betaE, _cLeak;
    SignalOut _qLeak;
    bool _useEndStops = true;
    Chamber _ch1, _ch2;
    double _cxLim = 0.0; // filtered end-stop force wave, kept between steps
    // Minimum chamber volumes, recomputed only when Beta_e, the areas or me change.
    double _V1min = 0.0, _V2min = 0.0;
    std::array<double, 4> _vMinKey{};
};

} // namespace koppla::tlm
