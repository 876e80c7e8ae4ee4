#include "tlm/components/signal/SignalAdditiveNoise.hpp"

namespace koppla::tlm {

void SignalAdditiveNoise::configure(Configurator& c) {
    c.description("Adds white Gaussian noise of standard deviation std_dev to the input");
    c.input("in", "", "", 0.0, _in);
    c.input("std_dev", "Amplitude Variance", "", 1.0, _stdDev);
    c.output("out", "", "", _out);
    c.disableStartValue("out", sig::value);
    // Not in Hopsan; as SignalNoiseGenerator's (HopsanRandom.hpp).
    c.constant("seed", "Random seed (koppla; 0: derived from the component's name, 1: Hopsan's)",
               "", 0, _seed);
}

// As Hopsan, the first value is drawn here. std_dev is a standard deviation (Hopsan's description
// says variance; its code multiplies a unit normal by it).
void SignalAdditiveNoise::initialize() {
    _random.reseed(_seed == 0 ? HopsanRandom::seedFromName(fullName())
                              : static_cast<std::uint32_t>(_seed));
    step(_startTime);
}

void SignalAdditiveNoise::step(double) {
    _out.set(_in() + _stdDev() * _random.gaussian());
}

} // namespace koppla::tlm
