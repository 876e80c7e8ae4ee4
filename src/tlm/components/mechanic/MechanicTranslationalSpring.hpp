#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// A TLM spring: a lossless line with Zc = k dt / (1 - alpha)
// (docs/components/MechanicTranslationalSpring.md).
class MechanicTranslationalSpring final : public ComponentOf<MechanicTranslationalSpring, Kind::C> {
  public:
    static constexpr std::string_view kTypeName = "MechanicTranslationalSpring";
    void initialize() override;
    void step(double time) override;

    static double impedance(double k, double alpha, double dt) { return k * dt / (1.0 - alpha); }

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicNode _p1, _p2;
    SignalIn _k;
    double _alpha = 0.0;
};

} // namespace koppla::tlm
