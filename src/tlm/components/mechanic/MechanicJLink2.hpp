#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/mechanic/JLink.hpp"

namespace koppla::tlm {

// Crank link between two translational ports (moving together) and a rotational inertia, Q-type
// (Hopsan's generated MechanicJLink2) (docs/components/MechanicJLink2.md).
class MechanicJLink2 final : public ComponentOf<MechanicJLink2, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicJLink2";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    CrankLink<2>::Inputs inputs() const {
        return {_JL(), _BL(), _link(), _x0(), _thetamin(), _thetamax()};
    }
    std::array<MechanicNode, 2> _pm;
    RotationalNode _pmr2;
    SignalIn _JL, _BL, _link, _x0, _thetamin, _thetamax;
    CrankLink<2> _crank;
};

} // namespace koppla::tlm
