#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// A translational spring (TLM element) that carries no force while slack, x1 + x2 > 0
// (docs/components/MechanicTranslationalSpringWithSlack.md).
class MechanicTranslationalSpringWithSlack final
    : public ComponentOf<MechanicTranslationalSpringWithSlack, Kind::C> {
  public:
    static constexpr std::string_view kTypeName = "MechanicTranslationalSpringWithSlack";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicNode _p1, _p2;
    SignalIn _k;
};

} // namespace koppla::tlm
