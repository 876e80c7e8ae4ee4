#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Plug, Q-type: no flow, the pressure of the wave (at least 0) (docs/components/HydraulicPlugQ.md).
class HydraulicPlugQ final : public ComponentOf<HydraulicPlugQ, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicPlugQ";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1;
};

} // namespace koppla::tlm
