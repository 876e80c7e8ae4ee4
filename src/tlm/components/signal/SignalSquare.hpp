#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Square: out = in*in (docs/components/SignalSquare.md).
class SignalSquare final : public ComponentOf<SignalSquare, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalSquare";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out;
};

} // namespace koppla::tlm
