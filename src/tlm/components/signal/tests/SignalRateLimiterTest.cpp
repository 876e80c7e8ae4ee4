#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <algorithm>

using koppla::testing::TlmHarness;

// A pulse 0 -> 1 -> 0 (high for samples 10..99, dt = 0.01) through limits c_up = 2/s and
// c_down = -0.5/s: the output rises at 2/s from sample 10 (0.02 per step, reaching 1 at sample 59),
// holds, then falls at 0.5/s from sample 100 (0.005 per step, reaching 0 at sample 299).
TEST(SignalRateLimiter, RisesAndFallsAtTheLimitedRates) {
    TlmHarness h;
    h.add("SignalPulse", "P", {{"t_start#Value", 0.1}, {"t_end#Value", 1.0}});
    h.add("SignalRateLimiter", "L", {{"c_up#Value", 2.0}, {"c_down#Value", -0.5}});
    h.connect("P", "out", "L", "in");
    h.run(3.5, 0.01);
    const auto y = h.series("L#out#Value");
    ASSERT_EQ(y.size(), 351u);
    for (std::size_t i = 0; i < y.size(); ++i) {
        const double n = double(i);
        double expected = 0.0;
        if (i >= 10 && i < 100) expected = std::min(1.0, 0.02 * (n - 9.0));
        else if (i >= 100) expected = std::max(0.0, 1.0 - 0.005 * (n - 99.0));
        EXPECT_REL_NEAR_FLOOR(y[i], expected, 1e-9, 1.0) << "sample " << i;
    }
}

// Slow inputs pass unchanged, and the output starts at the input (Hopsan's initialize).
TEST(SignalRateLimiter, SlowInputPassesThrough) {
    TlmHarness h;
    // Ramp of slope 0.5/s, below c_up = 1/s.
    h.add("SignalRamp", "R",
          {{"y_0#Value", 3.0}, {"y_A#Value", 0.5}, {"t_start#Value", 0.0}, {"t_end#Value", 1.0}});
    h.add("SignalRateLimiter", "L");
    h.connect("R", "out", "L", "in");
    h.run(1.0, 0.01);
    const auto u = h.series("R#out#Value");
    const auto y = h.series("L#out#Value");
    EXPECT_EQ(y[0], 3.0);
    for (std::size_t i = 0; i < y.size(); ++i) EXPECT_EQ(y[i], u[i]);
}
