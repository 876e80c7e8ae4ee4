#pragma once
#include "tlm/components/hydraulic/HydraulicDummyC.hpp"

namespace koppla::tlm {

// Hopsan's Q-type benchmark load: a loop of `in` iterations per step
// (docs/components/HydraulicDummyQ.md).
class HydraulicDummyQ final : public ComponentOf<HydraulicDummyQ, Kind::Q> {
public:
    static constexpr std::string_view kTypeName = "HydraulicDummyQ";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1;
    SignalIn _in;
};

} // namespace koppla::tlm
