#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Product of two signals: out = in1 in2 (unconnected inputs are 1).
class SignalMultiply final : public ComponentOf<SignalMultiply, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalMultiply";
    void initialize() override { step(_startTime); }
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalIn _in1, _in2;
    SignalOut _out;
};

} // namespace koppla::tlm
