#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Square wave: y_0 before t_start, then y_0 + y_A while sin(2 pi f (t - t_start)) >= 0 and
// y_0 - y_A otherwise.
class SignalSquareWave final : public ComponentOf<SignalSquareWave, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalSquareWave";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalIn _y0, _yA, _f, _tStart;
    SignalOut _out;
};

} // namespace koppla::tlm
