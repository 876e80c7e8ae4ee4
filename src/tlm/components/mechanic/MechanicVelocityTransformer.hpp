#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// A velocity (and position) source: v = v_in, x = x_in if x is connected, else the integral of v
// (docs/components/MechanicVelocityTransformer.md).
class MechanicVelocityTransformer final : public ComponentOf<MechanicVelocityTransformer, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicVelocityTransformer";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:

    MechanicNode _pm1;
    SignalIn _v, _x;
    double _me = 10.0;
    bool _xConnected = false;
    Integrator _position;
};

} // namespace koppla::tlm
