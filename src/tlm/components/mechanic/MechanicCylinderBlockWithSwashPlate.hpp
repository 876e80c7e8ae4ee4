#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// Cylinder block on a swash plate: the pistons of multiport P1 stroke with the block's rotation on P2, whose inertia is integrated here (docs/components/MechanicCylinderBlockWithSwashPlate.md).
class MechanicCylinderBlockWithSwashPlate final : public ComponentOf<MechanicCylinderBlockWithSwashPlate, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "MechanicCylinderBlockWithSwashPlate";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    MechanicMultiNode _p1;
    RotationalNode _p2;
    SignalIn _B, _r, _offset, _angle;
    SignalOut _torque, _movement;
    double _J = 0.1, _mp = 0.001, _rp = 0.01;
    double _a2 = 0.0;
    SecondOrderTransferFunction _filterA; // a2 = u / (J s^2 + b s)
    FirstOrderTransferFunction _filterW;  // w2 = u / (J s + b)
};

} // namespace koppla::tlm
