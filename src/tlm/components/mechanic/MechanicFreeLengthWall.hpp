#pragma once
#include "tlm/Component.hpp"
#include "tlm/numerics/TransferFunction.hpp"

namespace koppla::tlm {

// A wall with free travel: the port moves freely (f = 0, damped by B + Zc) until its position
// reaches stop_pos, where it stops dead (docs/components/MechanicFreeLengthWall.md).
class MechanicFreeLengthWall final : public ComponentOf<MechanicFreeLengthWall, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicFreeLengthWall";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicNode _pm1;
    SignalIn _B;
    double _me = 1.0;
    double _stopPos = 0.0;
    FirstOrderTransferFunction _filterX; // x = -c / ((B + Zc) s)
    FirstOrderTransferFunction _filterV; // v = -c / (B + Zc)
};

} // namespace koppla::tlm
