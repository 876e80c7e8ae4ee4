#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Reads all variables of a mechanic node: f, v, x, c, Zc, me
// (docs/components/MechanicNodeSensor.md).
class MechanicNodeSensor final : public ComponentOf<MechanicNodeSensor, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "MechanicNodeSensor";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicNode _p1;
    SignalOut _f, _v, _x, _c, _Zc, _me;
};

} // namespace koppla::tlm
