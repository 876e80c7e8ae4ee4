#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Dead zone: 0 inside (u_dstart, u_dend), the input shifted by the nearer edge outside
// (docs/components/SignalDeadZone.md).
class SignalDeadZone final : public ComponentOf<SignalDeadZone, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalDeadZone";
    void initialize() override { step(_startTime); }
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in, _start, _end;
    SignalOut _out;
};

} // namespace koppla::tlm
