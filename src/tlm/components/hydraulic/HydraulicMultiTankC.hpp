#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// A tank with a multiport: constant pressure and zero impedance on every connection
// (docs/components/HydraulicMultiTankC.md).
class HydraulicMultiTankC final : public ComponentOf<HydraulicMultiTankC, Kind::C> {
public:
    static constexpr std::string_view kTypeName = "HydraulicMultiTankC";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicMultiNode _mp;
    double _p = 1e5;
};

} // namespace koppla::tlm
