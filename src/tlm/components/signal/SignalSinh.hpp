#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Hyperbolic sine: out = sinh(in) (docs/components/SignalSinh.md).
class SignalSinh final : public ComponentOf<SignalSinh, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalSinh";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out;
};

} // namespace koppla::tlm
