#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Quotient of two signals: out = in1 / in2. A zero divisor at the start gives out = 0; during the
// simulation it is an error that stops the run (Hopsan stops the simulation there).
class SignalDivide final : public ComponentOf<SignalDivide, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalDivide";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalIn _in1, _in2;
    SignalOut _out;
};

} // namespace koppla::tlm
