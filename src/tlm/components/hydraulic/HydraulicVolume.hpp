#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// A volume between two ports: a TLM line of one step's delay (docs/components/HydraulicVolume.md).
class HydraulicVolume final : public ComponentOf<HydraulicVolume, Kind::C> {
public:
    static constexpr std::string_view kTypeName = "HydraulicVolume";
    void initialize() override;
    void step(double time) override;

    // Zc = Beta_e/V * dt/(1 - alpha)
    static double impedance(double V, double betaE, double alpha, double dt) {
        return betaE / V * dt / (1.0 - alpha);
    }

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2;
    SignalIn _alpha;
    double _V = 1e-3;
    double _betaE = 1e9;
    double _pHigh = 2e7;
    double _Zc = 0.0; // fixed at initialize(), with the alpha of that moment (as Hopsan)
};

} // namespace koppla::tlm
