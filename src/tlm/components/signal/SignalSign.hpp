#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Sign: out = 1 for in >= 0 (zero included, as Hopsan), else -1 (docs/components/SignalSign.md).
class SignalSign final : public ComponentOf<SignalSign, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalSign";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out;
};

} // namespace koppla::tlm
