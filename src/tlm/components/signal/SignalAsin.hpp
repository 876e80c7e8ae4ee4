#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Arc sine: out = asin(in), in clamped to [-1, 1] with error = 1 outside
// (docs/components/SignalAsin.md).
class SignalAsin final : public ComponentOf<SignalAsin, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalAsin";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in;
    SignalOut _out, _error;
};

} // namespace koppla::tlm
