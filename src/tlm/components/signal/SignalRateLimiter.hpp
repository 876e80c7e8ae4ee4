#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Rate limiter: out follows in, but moves by at most c_up dt (rising) or c_down dt (falling) per
// step. c_down is a negative rate.
class SignalRateLimiter final : public ComponentOf<SignalRateLimiter, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalRateLimiter";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalIn _cUp, _cDown, _in;
    SignalOut _out;
};

} // namespace koppla::tlm
