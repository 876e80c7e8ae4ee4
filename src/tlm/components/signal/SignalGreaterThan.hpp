#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Comparison: out = 1 if in > x_limit, else 0.
class SignalGreaterThan final : public ComponentOf<SignalGreaterThan, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalGreaterThan";
    void initialize() override { step(_startTime); }
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalIn _in, _xLimit;
    SignalOut _out;
};

} // namespace koppla::tlm
