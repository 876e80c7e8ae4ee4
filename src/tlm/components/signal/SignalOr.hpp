#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Logical or: out = 1 if in1 or in2 (or both) is true (> 0.5), else 0.
class SignalOr final : public ComponentOf<SignalOr, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalOr";
    void initialize() override { step(_startTime); }
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalIn _in1, _in2;
    SignalOut _out;
};

} // namespace koppla::tlm
