#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>

using koppla::testing::TlmHarness;

// From t_start: y_0 + y_A during the first half of each period 1/f, y_0 - y_A during the second;
// y_0 before t_start. Edges at t_start + k/(2f) lie between step times.
TEST(SignalSquareWave, HalfPeriods) {
    const double y0 = 1.0, yA = 0.5, f = 2.0, t0 = 0.105;
    TlmHarness h;
    h.add("SignalSquareWave", "W",
          {{"y_0#Value", y0}, {"y_A#Value", yA}, {"f#Value", f}, {"t_start#Value", t0}});
    h.run(2.0, 0.01);
    const auto y = h.series("W#out#Value");
    for (std::size_t i = 0; i < y.size(); ++i) {
        const double t = 0.01 * double(i);
        double expected = y0;
        if (t >= t0) expected = std::fmod(t - t0, 1.0 / f) < 0.5 / f ? y0 + yA : y0 - yA;
        EXPECT_EQ(y[i], expected) << "t = " << t;
    }
}

// Hopsan writes y_0 at the start even when the wave starts at t = 0; the first step is high.
TEST(SignalSquareWave, StartsAtBaseValue) {
    TlmHarness h;
    h.add("SignalSquareWave", "W", {{"y_0#Value", 1.0}, {"y_A#Value", 0.5}});
    h.run(0.1, 0.01);
    const auto y = h.series("W#out#Value");
    EXPECT_EQ(y[0], 1.0);
    EXPECT_EQ(y[1], 1.5);
}
