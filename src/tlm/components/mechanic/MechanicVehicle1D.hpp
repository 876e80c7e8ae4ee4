#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// A vehicle of mass Mc on wheels of radius rwheel, driven by the torques of its two axles Pmr1
// and Pmr2, against aerodynamic drag and rolling resistance, Q-type (Hopsan's generated
// MechanicVehicle1D) (docs/components/MechanicVehicle1D.md).
class MechanicVehicle1D final : public ComponentOf<MechanicVehicle1D, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicVehicle1D";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    void resistances(double M); // fd and fre from the current speed
    void updateDelayedParts(double M, double r);

    RotationalNode _p1, _p2;
    SignalIn _Mc, _cfr, _CdA, _rwheel, _rho;
    SignalOut _vcOut, _xcOut, _fdOut, _frOut;
    double _vc = 0.0, _xc = 0.0, _a1 = 0.0, _T1 = 0.0, _T2 = 0.0, _fd = 0.0, _fre = 0.0;
    double _dV = 0.0, _dX = 0.0, _dA = 0.0;
};

} // namespace koppla::tlm
