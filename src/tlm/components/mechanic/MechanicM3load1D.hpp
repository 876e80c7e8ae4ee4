#pragma once
#include "tlm/Component.hpp"

#include <array>

namespace koppla::tlm {

// Three masses: M1 (port Pm1) with M2 (Pm2) and M3 (Pm3) sliding on it, each with viscous and
// numerical dry friction to the ground and between M1 and M2, M1 and M3, and stroke limits,
// Q-type (Hopsan's generated MechanicM3load1D, Special/MechanicB)
// (docs/components/MechanicM3load1D.md).
class MechanicM3load1D final : public ComponentOf<MechanicM3load1D, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicM3load1D";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    struct Params {
        double m[3], b[3], fc[3], b12, b13, fc12, fc13, bfc, lo[3], hi[3];
    };
    struct Frictions {
        double F1, F2, F3, F12, F13; // the numerical dry friction forces
    };
    Params params() const;
    Frictions frictions(const Params& p, const std::array<double, 9>& s) const;
    void updateDelayedParts(const Params& p);

    std::array<MechanicNode, 3> _pm;
    SignalIn _fc1, _fc2, _fc3, _fc12, _fc13, _m1, _m2, _m3, _b1, _b2, _b3, _b12, _b13, _bfc;
    std::array<SignalIn, 3> _lo, _hi, _offset, _direction;
    std::array<SignalOut, 3> _position, _velocity, _friction;
    SignalOut _friction12, _friction13;
    // The previous solution (the Newton start): v1, v2, v3, x1, x2, x3, f1, f2, f3.
    std::array<double, 9> _s{};
    std::array<double, 6> _d{}; // the delayed parts of the trapezoids: v1..v3, x1..x3
};

} // namespace koppla::tlm
