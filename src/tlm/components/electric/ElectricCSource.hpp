#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Electric C-type source: the wave variable and impedance from signals
// (docs/components/ElectricCSource.md).
class ElectricCSource final : public ComponentOf<ElectricCSource, Kind::C> {
public:
    static constexpr std::string_view kTypeName = "ElectricCSource";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    ElectricNode _p1;
    SignalIn _c, _Zc;
};

} // namespace koppla::tlm
