#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Unit delay: out = in, where the engine's sort makes the readers of out see the value of the
// previous step. It is the one signal component the algebraic-loop sort ignores (by its type
// name), so it breaks loops.
class SignalUnitDelay final : public ComponentOf<SignalUnitDelay, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalUnitDelay";
    void initialize() override { step(_startTime); }
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalIn _in;
    SignalOut _out;
};

} // namespace koppla::tlm
