#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Resistor with its conductance as a signal input: I = Conduct (U1 - U2)
// (docs/components/ElectricVarResistor.md).
class ElectricVarResistor final : public ComponentOf<ElectricVarResistor, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "ElectricVarResistor";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    ElectricNode _p1, _p2;
    SignalIn _G;
};

} // namespace koppla::tlm
