#pragma once
#include "tlm/components/connectivity/InterfaceComponent.hpp"

namespace koppla::tlm {

// C type: the outside supplies the wave variable and impedance (c, Zc) and reads w, T, a, Je
// (docs/components/MechanicRotationalInterfaceC.md).
class MechanicRotationalInterfaceC final
    : public PowerInterface<MechanicRotationalInterfaceC, Kind::C, RotationalNode> {
  public:
    static constexpr std::string_view kTypeName = "MechanicRotationalInterfaceC";
    MechanicRotationalInterfaceC() : PowerInterface(bit(rot::c) | bit(rot::Zc)) {}

  protected:
    void configure(Configurator& c) override;
};

} // namespace koppla::tlm
