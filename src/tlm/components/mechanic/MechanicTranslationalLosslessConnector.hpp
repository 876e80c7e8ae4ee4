#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// A massless rigid rod between two C components
// (docs/components/MechanicTranslationalLosslessConnector.md): v2 = (c1 - c2) / (Zc1 + Zc2), so f1
// = f2.
class MechanicTranslationalLosslessConnector final
    : public ComponentOf<MechanicTranslationalLosslessConnector, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicTranslationalLosslessConnector";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicNode _p1, _p2;
    Integrator _position; // x2 = integral of v2 (trapezoid)
    double _length = 0.0; // x1 + x2, fixed by the start positions
};

} // namespace koppla::tlm
