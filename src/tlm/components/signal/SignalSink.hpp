#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// A scope: reads any number of signals and does nothing with them (they are logged anyway).
class SignalSink final : public ComponentOf<SignalSink, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalSink";
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalMultiIn _in, _inRight;
    SignalIn _inBottom;
};

} // namespace koppla::tlm
