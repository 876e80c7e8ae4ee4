#pragma once
#include "tlm/components/connectivity/InterfaceComponent.hpp"

namespace koppla::tlm {

// C type: the outside supplies the wave variable and impedance (c, Zc) and reads U, I
// (docs/components/ElectricInterfaceC.md).
class ElectricInterfaceC final : public PowerInterface<ElectricInterfaceC, Kind::C, ElectricNode> {
  public:
    static constexpr std::string_view kTypeName = "ElectricInterfaceC";
    ElectricInterfaceC() : PowerInterface(bit(elec::c) | bit(elec::Zc)) {}

  protected:
    void configure(Configurator& c) override;
};

} // namespace koppla::tlm
