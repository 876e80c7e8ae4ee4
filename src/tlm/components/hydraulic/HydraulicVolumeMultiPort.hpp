#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// A volume with any number of connections: one TLM junction (docs/theory/components.md).
class HydraulicVolumeMultiPort final : public ComponentOf<HydraulicVolumeMultiPort, Kind::C> {
public:
    static constexpr std::string_view kTypeName = "HydraulicVolumeMultiPort";
    void initialize() override;
    void step(double time) override;

    // Zc = N*Beta_e/(2V) * dt/(1 - alpha)
    static double impedance(std::size_t n, double V, double betaE, double alpha, double dt) {
        return double(n) * betaE / (2.0 * V) * dt / (1.0 - alpha);
    }

protected:
    void configure(Configurator& c) override;

private:
    HydraulicMultiNode _p1;
    SignalIn _V, _betaE, _alpha;
    double _pHigh = 2e7;
    // The impedance, recomputed only when V, Beta_e or alpha change.
    double _Zc = 0.0, _lastV = 0.0, _lastBetaE = 0.0, _lastAlpha = 0.0;
};

} // namespace koppla::tlm
