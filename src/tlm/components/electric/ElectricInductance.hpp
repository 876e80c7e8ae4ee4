#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Series inductor, Q-type: L dI/dt = U1 - U2 by the trapezoidal rule
// (docs/components/ElectricInductance.md).
class ElectricInductance final : public ComponentOf<ElectricInductance, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "ElectricInductance";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    ElectricNode _p1, _p2;
    SignalIn _L;
    double _induct = 0.1;  // Induct, read once in initialize() as Hopsan
    double _delayed = 0.0; // -I2 - dt/(2L)(U1 - U2) of the previous step
};

} // namespace koppla::tlm
