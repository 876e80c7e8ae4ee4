#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/Hydraulics.hpp"

namespace koppla::tlm {

// 3/3 shuttle valve (closed centre): the spool is driven by the flow through two damping
// orifices from the P and T pressures and opens P-A or A-T
// (docs/components/Hydraulic33ShuttleValve.md).
class Hydraulic33ShuttleValve final : public ComponentOf<Hydraulic33ShuttleValve, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "Hydraulic33ShuttleValve";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _pp, _pt, _pa;
    SignalIn _Cq, _rho, _d, _fPA, _fAT, _xPA, _xAT;
    SignalOut _xvOut;
    double _xvMax = 0.01, _d1 = 1e-3, _d2 = 1e-3;
    double _K1 = 0.0, _K2 = 0.0, _A = 0.0; // from the start values
    // Hopsan's IntegratorLimited (trapezoidal; at a limit held there, input history cleared).
    double _xv = 0.0, _v1 = 0.0;
};

} // namespace koppla::tlm
