#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>
#include <numbers>

using koppla::testing::TlmHarness;

// y(t) = 0 before t_start, y_A sin(2 pi f (t - t_start - y_offset)) from t_start on.
TEST(SignalSineWave, ClosedForm) {
    const double f = 2.0, yA = 3.0, off = 0.05, t0 = 0.105;
    TlmHarness h;
    h.add("SignalSineWave", "S",
          {{"f#Value", f}, {"y_A#Value", yA}, {"y_offset#Value", off}, {"t_start#Value", t0}});
    h.run(1.0, 0.01);
    const auto y = h.series("S#out#Value");
    for (std::size_t i = 0; i < y.size(); ++i) {
        const double t = 0.01 * double(i);
        const double expected =
            t < t0 ? 0.0 : yA * std::sin(2.0 * std::numbers::pi * f * (t - t0 - off));
        EXPECT_REL_NEAR_FLOOR(y[i], expected, 1e-12, 1.0) << "t = " << t;
    }
}

// The first sample is computed at the start time: with a quarter-period offset it is -y_A.
TEST(SignalSineWave, FirstSampleAtStartTime) {
    TlmHarness h;
    // sin(2 pi 1 (0 - 0 - 0.25)) = sin(-pi/2) = -1
    h.add("SignalSineWave", "S", {{"y_A#Value", 2.0}, {"y_offset#Value", 0.25}});
    h.run(0.1, 0.01);
    EXPECT_REL_NEAR(h.series("S#out#Value")[0], -2.0, 1e-12);
}
