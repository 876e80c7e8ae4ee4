#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// A force source: c = F, Zc = 0 (docs/components/MechanicForceTransformer.md).
class MechanicForceTransformer final : public ComponentOf<MechanicForceTransformer, Kind::C> {
  public:
    static constexpr std::string_view kTypeName = "MechanicForceTransformer";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicNode _p1;
    SignalIn _F;
};

} // namespace koppla::tlm
