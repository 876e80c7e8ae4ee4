#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/mechanic/CoulombFrictionIntegrator.hpp"
#include "tlm/components/mechanic/TranslationalMultiPorts.hpp"

namespace koppla::tlm {

// MechanicTranslationalMassWithCoulombFriction with multiports P1 and P2
// (docs/components/MechanicTranslationalMassWithCoulombFrictionAndMultiPorts.md).
class MechanicTranslationalMassWithCoulombFrictionAndMultiPorts final
    : public ComponentOf<MechanicTranslationalMassWithCoulombFrictionAndMultiPorts, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName =
        "MechanicTranslationalMassWithCoulombFrictionAndMultiPorts";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicMultiNode _p1, _p2;
    SignalIn _b, _fs, _fk, _xMin, _xMax;
    double _m = 100.0;
    CoulombFrictionIntegrator _integrator;
    TranslationalMultiPorts _ports;
};

} // namespace koppla::tlm
