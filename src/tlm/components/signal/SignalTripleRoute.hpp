#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Selector: out = in1 if route < limit12, else in2 if route < limit23, else in3.
class SignalTripleRoute final : public ComponentOf<SignalTripleRoute, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalTripleRoute";
    void initialize() override { step(_startTime); }
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalIn _in1, _in2, _in3, _route;
    SignalOut _out;
    double _limit12 = 0.0, _limit23 = 0.0;
};

} // namespace koppla::tlm
