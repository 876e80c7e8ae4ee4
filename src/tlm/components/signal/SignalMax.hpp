#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// The largest of any number of signals on the multiport "in" (0 when nothing is connected)
// (docs/components/SignalMax.md).
class SignalMax final : public ComponentOf<SignalMax, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalMax";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalMultiIn _in;
    SignalOut _out;
};

} // namespace koppla::tlm
