#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// A tank: a C-type port with constant pressure and zero impedance (docs/theory/components.md).
class HydraulicTankC final : public ComponentOf<HydraulicTankC, Kind::C> {
public:
    static constexpr std::string_view kTypeName = "HydraulicTankC";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1;
    double _p = 1e5;
};

} // namespace koppla::tlm
