#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Writes a mechanic node's force, velocity, position and equivalent mass from signals, Q-type
// (docs/components/MechanicTranslationalQSource.md).
class MechanicTranslationalQSource final
    : public ComponentOf<MechanicTranslationalQSource, Kind::Q> {
  public:
    static constexpr std::string_view kTypeName = "MechanicTranslationalQSource";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicNode _p1;
    SignalIn _f, _v, _x, _me;
};

} // namespace koppla::tlm
