#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Fuel tank, C-type: the port pressure is the gas pressure plus the fuel's hydrostatic head,
// which falls as the fuel is drawn (docs/components/HydraulicFuelTankG.md).
class HydraulicFuelTankG final : public ComponentOf<HydraulicFuelTankG, Kind::C> {
public:
    static constexpr std::string_view kTypeName = "HydraulicFuelTankG";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _pT;
    SignalIn _gx, _rhofuel, _p0, _hf, _massfuel0, _massfuelmax;
    SignalOut _massfuel, _consfuel;
    // Read once in initialize(), as Hopsan (only gx is read every step).
    double _rho = 0.0, _p0c = 0.0, _hfc = 0.0, _m0 = 0.0, _mMax = 0.0;
    double _consumed = 0.0, _delayed = 0.0;
};

} // namespace koppla::tlm
