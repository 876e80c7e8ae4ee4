#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Logical not: out = 0 if in is true (> 0.5), else 1.
class SignalNot final : public ComponentOf<SignalNot, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalNot";
    void initialize() override { step(_startTime); }
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalIn _in;
    SignalOut _out;
};

} // namespace koppla::tlm
