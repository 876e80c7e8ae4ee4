#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Electric Q-type source: voltage and current from signals (docs/components/ElectricQSource.md).
class ElectricQSource final : public ComponentOf<ElectricQSource, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "ElectricQSource";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    ElectricNode _p1;
    SignalIn _u, _i;
};

} // namespace koppla::tlm
