#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Sum of any number of signals on the multiport "in" (0 when nothing is connected).
class SignalSum final : public ComponentOf<SignalSum, Kind::S> {
public:
    static constexpr std::string_view kTypeName = "SignalSum";
    void initialize() override { step(_startTime); }
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    SignalMultiIn _in;
    SignalOut _out;
};

} // namespace koppla::tlm
