#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Round down: out = floor(in) (docs/components/SignalFloor.md).
class SignalFloor final : public ComponentOf<SignalFloor, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalFloor";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out;
};

} // namespace koppla::tlm
