#pragma once
#include "tlm/Component.hpp"
#include "tlm/components/signal/HopsanRandom.hpp"

namespace koppla::tlm {

// White Gaussian noise: out = std_dev N(0, 1), a new value every step
// (docs/components/SignalNoiseGenerator.md).
class SignalNoiseGenerator final : public ComponentOf<SignalNoiseGenerator, Kind::S> {
  public:
    static constexpr std::string_view kTypeName = "SignalNoiseGenerator";
    void initialize() override;
    void step(double time) override;

  protected:
    void configure(Configurator& c) override;

  private:
    SignalIn _stdDev;
    SignalOut _out;
    int _seed = 0;
    HopsanRandom _random;
};

} // namespace koppla::tlm
