#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Constant source: the output keeps its start value `y#Value` (default 1); nothing else writes
// the node, so neither initialize() nor step() has anything to do.
class SignalConstant final : public ComponentOf<SignalConstant, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalConstant";
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalOut _y;
};

} // namespace koppla::tlm
