#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/DoubleIntegrator.hpp"

namespace koppla::tlm {

// A mass at the end P2 of a lever about a fixed pivot; P1 sits at L_1 from the pivot, P2 at
// L_1 + L_2, so P2 moves w = (L_1 + L_2)/L_1 times as far as P1
// (docs/components/MechanicTranslationalMassWithLever.md):
// m v2' + (B + Zc1/w^2 + Zc2) v2 = c1/w - c2, v1 = -v2/w, f1 = w (c1/w - Zc1 v2 / w^2).
class MechanicTranslationalMassWithLever final
    : public ComponentOf<MechanicTranslationalMassWithLever, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicTranslationalMassWithLever";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicNode _p1, _p2;
    SignalIn _m, _B;
    double _L1 = 1.0, _L2 = 1.0, _w = 1.0;
    DampedDoubleIntegrator _integrator;
};

} // namespace koppla::tlm
