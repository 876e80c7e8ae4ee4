#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/mechanic/CoulombFrictionIntegrator.hpp"

namespace koppla::tlm {

// A rotational inertia with viscous and Coulomb friction and angle limits on P2
// (docs/components/MechanicRotationalInertiaWithCoulombFriction.md):
// J w2' + (B + Zc1 + Zc2) w2 = c1 - c2 - T_f, T_f the static / kinetic friction torque.
class MechanicRotationalInertiaWithCoulombFriction final
    : public ComponentOf<MechanicRotationalInertiaWithCoulombFriction, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicRotationalInertiaWithCoulombFriction";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    RotationalNode _p1, _p2;
    SignalIn _J, _B, _aMin, _aMax;
    double _ts = 50.0, _tk = 45.0;
    CoulombFrictionIntegrator _integrator;
};

} // namespace koppla::tlm
