#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/signal/HopsanRandom.hpp"

namespace koppla::tlm {

// Additive white Gaussian noise: out = in + std_dev N(0, 1)
// (docs/components/SignalAdditiveNoise.md).
class SignalAdditiveNoise final : public ComponentOf<SignalAdditiveNoise, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalAdditiveNoise";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _in, _stdDev;
    SignalOut _out;
    int _seed = 0;
    HopsanRandom _random;
};

} // namespace koppla::tlm
