#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/mechanic/JLink.hpp"

namespace koppla::tlm {

// Crank link between a translational port and a rotational inertia, Q-type (Hopsan's generated
// MechanicJLink) (docs/components/MechanicJLink.md).
class MechanicJLink final : public ComponentOf<MechanicJLink, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicJLink";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    CrankLink<1>::Inputs inputs() const {
        return {_JL(), _BL(), _link(), _x0(), _thetamin(), _thetamax()};
    }
    std::array<MechanicNode, 1> _pm;
    RotationalNode _pmr2;
    SignalIn _JL, _BL, _link, _x0, _thetamin, _thetamax;
    SignalIn _theta0;
    CrankLink<1> _crank;
};

} // namespace koppla::tlm
