#pragma once
#include "tlm/Component.hpp"

namespace koppla::tlm {

// Hopsan's C-type benchmark load: a loop of `in` iterations per step
// (docs/components/HydraulicDummyC.md).
class HydraulicDummyC final : public ComponentOf<HydraulicDummyC, Kind::C> {
public:
    static constexpr std::string_view kTypeName = "HydraulicDummyC";
    void initialize() override;
    void step(double time) override;

protected:
    void configure(Configurator& c) override;

private:
    HydraulicNode _p1;
    SignalIn _in;
};

// The busy loop of Hopsan's benchmark components: a product that starts at 1 and is multiplied
// by i = 0, 1, ... while i < n, so 1 for n <= 0 and 0 otherwise; the work grows with n.
inline double benchmarkLoad(double n) {
    double y = 1.0;
    for (int i = 0; i < n; ++i) y *= double(i);
    return y;
}

} // namespace koppla::tlm
