#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Pump with fixed displacement and laminar leakage, P1 inlet, P2 outlet
// (docs/components/HydraulicFixedDisplacementPump.md).
class HydraulicFixedDisplacementPump final
    : public ComponentOf<HydraulicFixedDisplacementPump, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicFixedDisplacementPump";
    void initialize() override;
    void step(double time) override;

    // Delivered flow q2 = qIdeal - Cl (p2 - p1) with p1 = c1 - Zc1 q2, p2 = c2 + Zc2 q2, solved
    // for q2.
    static double deliveredFlow(double qIdeal, double Cl, double c1, double c2, double Zc1,
                                double Zc2) {
        return (qIdeal + Cl * (c1 - c2)) / ((Zc1 + Zc2) * Cl + 1.0);
    }
    // Bounds q2 so that neither p1 = c1 - Zc1 q2 nor p2 = c2 + Zc2 q2 goes below zero. A port
    // with Zc = 0 (a tank) bounds nothing.
    static double limitFlowByPressure(double q2, double c1, double c2, double Zc1, double Zc2) {
        if (Zc2 > 0.0 && q2 < -c2 / Zc2) q2 = -c2 / Zc2;
        if (Zc1 > 0.0 && q2 > c1 / Zc1) q2 = c1 / Zc1;
        return q2;
    }

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2;
    SignalIn _n, _D, _Cl;
    SignalOut _angle;
};

} // namespace koppla::tlm
