#pragma once
#include "tlm/components/connectivity/InterfaceComponent.hpp"

namespace koppla::tlm {

// Q type: the outside supplies U, I and reads c, Zc (docs/components/ElectricInterfaceQ.md).
class ElectricInterfaceQ final : public PowerInterface<ElectricInterfaceQ, Kind::Q, ElectricNode> {
  public:
    static constexpr std::string_view kTypeName = "ElectricInterfaceQ";
    ElectricInterfaceQ() : PowerInterface(bit(elec::U) | bit(elec::I)) {}

  protected:
    void configure(Configurator& c) override;
};

} // namespace koppla::tlm
