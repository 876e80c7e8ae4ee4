#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Current source, Q-type: I = iin, U = c + Zc I (docs/components/ElectricIsource.md).
class ElectricIsource final : public ComponentOf<ElectricIsource, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "ElectricIsource";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    ElectricNode _p1;
    SignalIn _i;
};

} // namespace koppla::tlm
