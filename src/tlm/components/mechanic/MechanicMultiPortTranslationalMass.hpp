#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/mechanic/TranslationalMultiPorts.hpp"
#include "tlm/numerics/DoubleIntegrator.hpp"

namespace koppla::tlm {

// A translational mass whose ends P1 and P2 are multiports, with viscous friction and end stops
// (docs/components/MechanicMultiPortTranslationalMass.md):
// m v2' + (B + sum Zc1 + sum Zc2) v2 = sum c1 - sum c2.
class MechanicMultiPortTranslationalMass final
    : public ComponentOf<MechanicMultiPortTranslationalMass, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicMultiPortTranslationalMass";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicMultiNode _p1, _p2;
    SignalIn _m, _B, _xMin, _xMax;
    DampedDoubleIntegrator _integrator;
    TranslationalMultiPorts _ports;
};

} // namespace koppla::tlm
