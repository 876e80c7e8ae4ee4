#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Gain: out = k in.
class SignalGain final : public ComponentOf<SignalGain, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalGain";
    void initialize() override { step(_startTime); }
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalIn _in, _k;
    SignalOut _out;
};

} // namespace koppla::tlm
