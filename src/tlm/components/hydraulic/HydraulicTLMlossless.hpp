#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/Delay.hpp"

namespace koppla::tlm {

// A lossless transmission line of delay deltat and impedance Z_c
// (docs/components/HydraulicTLMlossless.md).
class HydraulicTLMlossless final : public ComponentOf<HydraulicTLMlossless, Kind::C> {
public:
    static constexpr std::string_view kTypeName = "HydraulicTLMlossless";
    void initialize() override;
    void step(double time) override;

    // Steps held in each delay buffer: the C->Q exchange adds one more step, so the total travel
    // time is (N + 1) dt. N = max(1, round((deltat - dt)/dt)), as Hopsan.
    static long bufferSteps(double deltat, double dt) {
        const long n = static_cast<long>((deltat - dt) / dt + 0.5);
        return n < 1 ? 1 : n;
    }

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2;
    SignalIn _alpha, _Zc;
    double _deltat = 0.1;
    Delay _c1, _c2; // the waves arriving at P1 and P2
};

} // namespace koppla::tlm
