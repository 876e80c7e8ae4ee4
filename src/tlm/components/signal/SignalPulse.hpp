#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Pulse: y_0 + y_A while t_start <= t + dt/2 < t_end, else y_0.
class SignalPulse final : public ComponentOf<SignalPulse, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalPulse";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalIn _y0, _yA, _tStart, _tEnd;
    SignalOut _out;
};

} // namespace koppla::tlm
