#pragma once
#include "tlm/components/connectivity/TlmInterface.hpp"

namespace koppla::tlm {

// Electric TLM co-simulation interface, C-type; as in Hopsan its port is hydraulic
// (docs/components/ElectricInterfaceTLM.md).
class ElectricInterfaceTLM final : public TlmInterface<ElectricInterfaceTLM, HydraulicNode> {
  public:
    static constexpr std::string_view kTypeName = "ElectricInterfaceTLM";

  protected:
    void configure(Configurator& c) override;
};

} // namespace koppla::tlm
