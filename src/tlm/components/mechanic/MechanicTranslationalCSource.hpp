#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Writes a mechanic node's wave variable and impedance from two signals, C-type
// (docs/components/MechanicTranslationalCSource.md).
class MechanicTranslationalCSource final
    : public ComponentOf<MechanicTranslationalCSource, Kind::C> {
  public:
    static constexpr std::string_view kTypeName = "MechanicTranslationalCSource";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    MechanicNode _p1;
    SignalIn _c, _Zc;
};

} // namespace koppla::tlm
