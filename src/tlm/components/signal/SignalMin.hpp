#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// The smallest of any number of signals on the multiport "in" (0 when nothing is connected)
// (docs/components/SignalMin.md).
class SignalMin final : public ComponentOf<SignalMin, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalMin";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalMultiIn _in;
    SignalOut _out;
};

} // namespace koppla::tlm
