#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Sine wave: 0 before t_start, then y_A sin(2 pi f (t - t_start - y_offset)).
class SignalSineWave final : public ComponentOf<SignalSineWave, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalSineWave";
    void initialize() override { step(_startTime); }
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalIn _f, _yA, _yOffset, _tStart;
    SignalOut _out;
};

} // namespace koppla::tlm
