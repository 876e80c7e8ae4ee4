#pragma once
#include "tlm/components/connectivity/TlmInterface.hpp"

namespace koppla::tlm {

// Translational TLM co-simulation interface, C-type (docs/components/MechanicInterfaceTLM.md).
class MechanicInterfaceTLM final : public TlmInterface<MechanicInterfaceTLM, MechanicNode> {
  public:
    static constexpr std::string_view kTypeName = "MechanicInterfaceTLM";

  protected:
    void configure(Configurator& c) override;
};

} // namespace koppla::tlm
