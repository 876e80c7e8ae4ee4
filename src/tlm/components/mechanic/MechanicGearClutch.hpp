#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// A gear with an inertia on its output Pmr2 and a slipping clutch on its input Pmr1 that
// transmits at most tmax, Q-type (Hopsan's generated MechanicGearClutch)
// (docs/components/MechanicGearClutch.md).
class MechanicGearClutch final : public ComponentOf<MechanicGearClutch, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicGearClutch";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    RotationalNode _p1, _p2;
    SignalIn _gearRatio, _tmax, _Jg, _Bg, _myfric, _wc;
    double _J = 0.0, _B = 0.0; // read once at the start, as Hopsan does
    // The previous solution (the Newton start) and the delayed parts of the trapezoids.
    double _w1 = 0.0, _w2 = 0.0, _a1 = 0.0, _a2 = 0.0, _T1 = 0.0, _T2 = 0.0;
    double _dW = 0.0, _dA2 = 0.0, _dA1 = 0.0;
    void updateDelayedParts(double g);
};

} // namespace koppla::tlm
