#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/mechanic/CoulombFrictionIntegrator.hpp"

namespace koppla::tlm {

// A translational mass with viscous and Coulomb friction and end stops on P2's position
// (docs/components/MechanicTranslationalMassWithCoulombFriction.md):
// m v2' + (b + Zc1 + Zc2) v2 = c1 - c2 - F_f, F_f the static / kinetic friction.
class MechanicTranslationalMassWithCoulombFriction final
    : public ComponentOf<MechanicTranslationalMassWithCoulombFriction, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicTranslationalMassWithCoulombFriction";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicNode _p1, _p2;
    SignalIn _b, _fs, _fk, _xMin, _xMax;
    double _m = 100.0;
    CoulombFrictionIntegrator _integrator;
    double _length = 0.0; // x1 + x2, fixed by the start positions
};

} // namespace koppla::tlm
