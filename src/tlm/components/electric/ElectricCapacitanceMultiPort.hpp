#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Capacitor to ground with one multiport, C-type: every connection meets at one voltage (the
// electric twin of HydraulicVolumeMultiPort) (docs/components/ElectricCapacitanceMultiPort.md).
class ElectricCapacitanceMultiPort final
    : public ComponentOf<ElectricCapacitanceMultiPort, Kind::C> {
public:
    static constexpr std::string_view kTypeName = "ElectricCapacitanceMultiPort";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    ElectricMultiNode _p1;
    SignalIn _alpha;
    double _C = 1e-4;
    double _Zc = 0.0; // fixed in initialize(), as Hopsan
};

} // namespace koppla::tlm
