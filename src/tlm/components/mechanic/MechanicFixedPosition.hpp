#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// A fixed point: v = 0, f = c (docs/components/MechanicFixedPosition.md).
class MechanicFixedPosition final : public ComponentOf<MechanicFixedPosition, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicFixedPosition";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicNode _pm1;
    double _me = 1.0;
};

} // namespace koppla::tlm
