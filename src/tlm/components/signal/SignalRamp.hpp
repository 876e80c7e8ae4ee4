#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Ramp: y_0 before t_start, linear to y_0 + y_A over [t_start, t_end), y_0 + y_A after.
class SignalRamp final : public ComponentOf<SignalRamp, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalRamp";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalIn _y0, _yA, _tStart, _tEnd;
    SignalOut _out;
};

} // namespace koppla::tlm
