#pragma once
// The pseudo-random numbers of Hopsan's noise components (docs/components/SignalNoiseGenerator.md).
// Hopsan draws from the C library's rand() and never seeds it; with glibc that is random()'s
// additive feedback generator x[i] = x[i-3] + x[i-31] (mod 2^32), output x[i] >> 1, from seed 1.
// This is that generator, one per component (no global state), so a model with one noise source
// reproduces Hopsan's numbers under glibc.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string_view>

namespace koppla::tlm {

class HopsanRandom {
  public:
    static constexpr double kRandMax = 2147483647.0;

    explicit HopsanRandom(std::uint32_t seed = 1) { reseed(seed); }

    // glibc's srandom(): a Lehmer sequence (16807, 2^31 - 1, by Schrage's method) fills the
    // 31 words, then 310 outputs are discarded.
    void reseed(std::uint32_t seed) {
        if (seed == 0) seed = 1;
        _state[0] = seed;
        std::int64_t word = static_cast<std::int32_t>(seed);
        for (int i = 1; i < kDegree; ++i) {
            const std::int64_t hi = word / 127773, lo = word % 127773;
            word = 16807 * lo - 2836 * hi;
            if (word < 0) word += 2147483647;
            _state[i] = static_cast<std::uint32_t>(word);
        }
        _front = kSeparation;
        _rear = 0;
        for (int i = 0; i < 10 * kDegree; ++i) next();
    }

    // The next value of rand(), in [0, 2^31 - 1].
    std::uint32_t next() {
        _state[_front] += _state[_rear];
        const std::uint32_t result = _state[_front] >> 1;
        if (++_front == kDegree) _front = 0;
        if (++_rear == kDegree) _rear = 0;
        return result;
    }

    // Hopsan's WhiteGaussianNoise::getValue(): Box-Muller from two uniforms in [0, 1] (the first
    // redrawn while it is 0), sqrt(-2 ln u1) cos(2 pi u2): zero mean, unit variance.
    double gaussian() {
        double u1 = 0.0;
        while (u1 == 0.0) u1 = double(next()) / kRandMax;
        const double u2 = double(next()) / kRandMax;
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }

    // A seed from a component's full name (FNV-1a), for components given no seed of their own:
    // reproducible from run to run, different from component to component.
    static std::uint32_t seedFromName(std::string_view name) {
        std::uint32_t h = 2166136261u;
        for (const char ch : name) h = (h ^ static_cast<unsigned char>(ch)) * 16777619u;
        return h == 0 ? 1 : h;
    }

  private:
    static constexpr int kDegree = 31, kSeparation = 3;
    std::uint32_t _state[kDegree] = {};
    int _front = kSeparation, _rear = 0;
};

} // namespace koppla::tlm
