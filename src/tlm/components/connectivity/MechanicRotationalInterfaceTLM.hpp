#pragma once
#include "tlm/components/connectivity/TlmInterface.hpp"

namespace koppla::tlm {

// Rotational TLM co-simulation interface, C-type
// (docs/components/MechanicRotationalInterfaceTLM.md).
class MechanicRotationalInterfaceTLM final
    : public TlmInterface<MechanicRotationalInterfaceTLM, RotationalNode> {
  public:
    static constexpr std::string_view kTypeName = "MechanicRotationalInterfaceTLM";

  protected:
    void configure(Configurator& c) override;
};

} // namespace koppla::tlm
