#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Two masses m1 (port Pm1) and m2 (Pm2) that slide against each other over a limited stroke
// (the relative motion on Pm3) with numerical dry friction, Q-type (Hopsan's generated
// MechanicM2load1D) (docs/components/MechanicM2load1D.md).
class MechanicM2load1D final : public ComponentOf<MechanicM2load1D, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicM2load1D";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    void updateDelayedParts();

    MechanicNode _p1, _p2, _p3;
    SignalIn _m1, _m2, _bL, _fc, _bfc, _xpmin, _xpmax;
    SignalOut _vtOut, _xtOut;
    // The previous solution (the Newton start): v1, v2, v3, x3, vt, xt, f1, f2, f3.
    std::array<double, 9> _s{};
    double _me3 = 0.0; // Hopsan writes Pm3's start equivalent mass back unchanged
    double _d31 = 0.0, _d41 = 0.0, _d42 = 0.0, _d42Newest = 0.0, _d51 = 0.0, _d61 = 0.0;
};

} // namespace koppla::tlm
