#pragma once
#include "tlm/components/connectivity/TlmInterface.hpp"

namespace koppla::tlm {

// Hydraulic TLM co-simulation interface, C-type (docs/components/HydraulicInterfaceTLM.md).
class HydraulicInterfaceTLM final : public TlmInterface<HydraulicInterfaceTLM, HydraulicNode> {
  public:
    static constexpr std::string_view kTypeName = "HydraulicInterfaceTLM";

  protected:
    void configure(Configurator& c) override;
};

} // namespace koppla::tlm
