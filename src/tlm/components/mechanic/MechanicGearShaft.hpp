#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// A torsion spring Ks (on side 2) behind a gear w1/w2 = gearRatio, C-type (Hopsan's generated
// MechanicGearShaft) (docs/components/MechanicGearShaft.md).
class MechanicGearShaft final : public ComponentOf<MechanicGearShaft, Kind::C> {
  public:
    static constexpr std::string_view kTypeName = "MechanicGearShaft";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    RotationalNode _p1, _p2;
    SignalIn _gearRatio, _Ks, _alpha;
    double _ks = 0.0, _a = 0.0;    // Ks and alpha as read at the start (Hopsan reads them once)
    double _alphaConstant = 0.3;   // Hopsan's constant "alpha", not used
    double _c1 = 0.0, _c2 = 0.0;   // the waves written last step
    double _c1f = 0.0, _c2f = 0.0; // the filtered waves, written on the next step
};

} // namespace koppla::tlm
