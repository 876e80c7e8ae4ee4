#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Laminar orifice q = Kc*(p1 - p2), solved in TLM form with cavitation (docs/theory/components.md).
class HydraulicLaminarOrifice final : public ComponentOf<HydraulicLaminarOrifice, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicLaminarOrifice";
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1, _p2;
    SignalIn _Kc;
};

} // namespace koppla::tlm
