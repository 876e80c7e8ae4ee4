#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Current controller (a DC/DC converter with a current set point and a loss resistance), Q-type,
// Hopsan's generated equations (docs/components/ElectricIcontroller.md).
class ElectricIcontroller final : public ComponentOf<ElectricIcontroller, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "ElectricIcontroller";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    double delayedPart(double iref) const;

    ElectricNode _p1, _p2;
    SignalIn _iref, _resist, _wf, _umin, _imax, _imin, _umax;
    // Read once in initialize(), as Hopsan (only iref is read every step).
    double _R = 0.0, _wfc = 0.0, _uminc = 0.0, _umaxc = 0.0;
    // The previous solution (the Newton start) and the filter's delayed part.
    double _i1 = 0.0, _i2 = 0.0, _u1 = 0.0, _u2 = 0.0, _delayed = 0.0;
};

} // namespace koppla::tlm
