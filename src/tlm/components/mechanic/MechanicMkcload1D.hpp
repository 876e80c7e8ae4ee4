#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// A mass-spring-damper load with numerical dry friction and stroke limits, Q-type (Hopsan's
// generated MechanicMkcload1D) (docs/components/MechanicMkcload1D.md).
class MechanicMkcload1D final : public ComponentOf<MechanicMkcload1D, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicMkcload1D";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    void updateDelayedParts();

    MechanicNode _p1, _p2;
    SignalIn _mL, _bL, _kL, _fc, _bfc, _xmin, _xmax;
    SignalOut _fs;
    // The previous solution (the Newton start) and the delayed parts of the trapezoids.
    double _x2 = 0.0, _v2 = 0.0, _f1 = 0.0, _f2 = 0.0;
    double _d11 = 0.0, _d12 = 0.0, _d12Newest = 0.0, _d21 = 0.0;
};

} // namespace koppla::tlm
