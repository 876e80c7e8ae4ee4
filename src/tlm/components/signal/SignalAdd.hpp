#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Sum of two signals: out = in1 + in2.
class SignalAdd final : public ComponentOf<SignalAdd, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalAdd";
    void initialize() override { step(_startTime); }
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalIn _in1, _in2;
    SignalOut _out;
};

} // namespace koppla::tlm
