#include "tlm/components/signal/SignalNoiseGenerator.hpp"

namespace koppla::tlm {

void SignalNoiseGenerator::configure(Configurator& c) {
    c.description("White Gaussian noise with standard deviation std_dev");
    c.input("std_dev", "Standard deviation", "", 1.0, _stdDev);
    c.output("out", "", "", _out, 0.0);
    // Not in Hopsan (its noise has one unseeded process-wide stream); see HopsanRandom.hpp.
    c.constant("seed", "Random seed (koppla; 0: derived from the component's name, 1: Hopsan's)",
               "", 0, _seed);
}

// As Hopsan, the first value is drawn here, so the first logged sample is already noise.
void SignalNoiseGenerator::initialize() {
    _random.reseed(_seed == 0 ? HopsanRandom::seedFromName(fullName())
                              : static_cast<std::uint32_t>(_seed));
    step(_startTime);
}

void SignalNoiseGenerator::step(double) {
    _out.set(_stdDev() * _random.gaussian());
}

} // namespace koppla::tlm
