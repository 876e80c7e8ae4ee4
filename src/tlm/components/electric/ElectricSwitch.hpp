#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Ideal switch, Q-type: conducting (state > 0.5) it joins the two ports' waves, open it carries
// no current (docs/components/ElectricSwitch.md).
class ElectricSwitch final : public ComponentOf<ElectricSwitch, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "ElectricSwitch";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    ElectricNode _p1, _p2;
    SignalIn _state;
};

} // namespace koppla::tlm
