#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Saturation: out = in limited to [y_lower, y_upper].
class SignalSaturation final : public ComponentOf<SignalSaturation, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalSaturation";
    void initialize() override { step(_startTime); }
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalIn _in, _yUpper, _yLower;
    SignalOut _out;
};

} // namespace koppla::tlm
