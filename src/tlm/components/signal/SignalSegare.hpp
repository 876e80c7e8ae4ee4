#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Area of a circular segment of height x in a circle of diameter diameter
// (docs/components/SignalSegare.md).
class SignalSegare final : public ComponentOf<SignalSegare, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalSegare";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _x, _diameter;
    SignalOut _area;
};

} // namespace koppla::tlm
