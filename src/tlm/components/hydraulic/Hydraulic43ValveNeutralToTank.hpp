#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/hydraulic/ValveSpool.hpp"
#include "tlm/numerics/Hydraulics.hpp"

namespace koppla::tlm {

// 4/3 directional valve whose neutral position connects A and B to T (motor float centre): the 4/3
// valve's four edges plus a neutral opening that closes as the spool leaves the centre
// (docs/components/Hydraulic43ValveNeutralToTank.md).
class Hydraulic43ValveNeutralToTank final
    : public ComponentOf<Hydraulic43ValveNeutralToTank, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "Hydraulic43ValveNeutralToTank";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _pp, _pt, _pa, _pb;
    SignalIn _in, _Cq, _rho, _d, _xvMax, _pC, _fPA, _fPB, _fAT, _fBT, _fC, _xPA, _xPB, _xAT, _xBT;
    SignalOut _xv;
    double _omegaH = 100.0, _deltaH = 10.0;
    ValveSpool _spool;
    FlowRoot _flowRoot;
};

} // namespace koppla::tlm
