#pragma once
#include "tlm/Component.hpp"
#include "tlm/HotMemory.hpp"
#include "tlm/components/signal/HopsanRandom.hpp"

#include <cstddef>

namespace koppla::tlm {

// Steady-state detector: out = 1 while the input is steady by one of three tests (sliding-window
// range, variance ratio, exponentially weighted R-test)
// (docs/components/SignalSteadyStateIdentifier.md).
class SignalSteadyStateIdentifier final : public ComponentOf<SignalSteadyStateIdentifier, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalSteadyStateIdentifier";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    double rangeTest();
    double varianceRatioTest();
    double rTest();
    void push(double x);

    SignalIn _in, _tol, _wl, _sd, _l1, _l2, _l3;
    SignalOut _out;
    int _method = 0, _seed = 0;
    HopsanRandom _random;
    HotVector<double> _window{0.0}, _noisy{0.0};
    std::size_t _windowId = 0; // the next slot to write: after a push, the oldest value
    double _delayedX = 0.0, _delayedXf = 0.0, _delayedDf = 0.0;
};

} // namespace koppla::tlm
