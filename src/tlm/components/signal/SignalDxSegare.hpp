#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Chord width of a circular segment: dA/dx = 2 sqrt((d - x) x) (docs/components/SignalDxSegare.md).
class SignalDxSegare final : public ComponentOf<SignalDxSegare, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalDxSegare";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _x, _diameter;
    SignalOut _width;
};

} // namespace koppla::tlm
