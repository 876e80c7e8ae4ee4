#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// The sum of the signals on "insum" minus the sum of those on "insub"
// (docs/components/SignalSub.md).
class SignalSub final : public ComponentOf<SignalSub, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalSub";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalMultiIn _insum, _insub;
    SignalOut _out;
};

} // namespace koppla::tlm
