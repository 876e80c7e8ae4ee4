#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Logical and: out = 1 if in1 and in2 are both true (> 0.5), else 0.
class SignalAnd final : public ComponentOf<SignalAnd, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalAnd";
    void initialize() override { step(_startTime); }
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalIn _in1, _in2;
    SignalOut _out;
};

} // namespace koppla::tlm
