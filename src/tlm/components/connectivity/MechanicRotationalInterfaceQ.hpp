#pragma once
#include "tlm/components/connectivity/InterfaceComponent.hpp"

namespace koppla::tlm {

// Q type: the outside supplies w, a, Je and reads c, Zc; the torque is computed, T = c + Zc w
// (docs/components/MechanicRotationalInterfaceQ.md).
class MechanicRotationalInterfaceQ final
    : public PowerInterface<MechanicRotationalInterfaceQ, Kind::Q, RotationalNode> {
  public:
    static constexpr std::string_view kTypeName = "MechanicRotationalInterfaceQ";
    MechanicRotationalInterfaceQ() : PowerInterface(bit(rot::w) | bit(rot::a) | bit(rot::Je)) {}
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;
};

} // namespace koppla::tlm
