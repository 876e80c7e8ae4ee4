#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// y(t) = y_0 for t < t_start, y_0 + y_A (t - t_start)/(t_end - t_start) on the ramp, y_0 + y_A
// after; the edges lie between step times so the closed form is unambiguous.
TEST(SignalRamp, BaseRampAndPlateau) {
    const double y0 = 1.0, yA = 2.0, t0 = 0.105, t1 = 0.305, dt = 0.01;
    TlmHarness h;
    h.add("SignalRamp", "R",
          {{"y_0#Value", y0}, {"y_A#Value", yA}, {"t_start#Value", t0}, {"t_end#Value", t1}});
    h.run(0.5, dt);
    const auto y = h.series("R#out#Value");
    ASSERT_EQ(y.size(), 51u);
    for (std::size_t i = 0; i < y.size(); ++i) {
        const double t = 0.01 * double(i);
        const double expected = t < t0 ? y0 : t < t1 ? y0 + yA * (t - t0) / (t1 - t0) : y0 + yA;
        EXPECT_REL_NEAR(y[i], expected, 1e-12) << "t = " << t;
    }
    EXPECT_REL_NEAR(y[20], 1.0 + 2.0 * 0.095 / 0.2, 1e-12); // t = 0.2: 1.95
}

// The start value is the base value even when the ramp has already begun (Hopsan's initialize).
TEST(SignalRamp, StartsAtBaseValue) {
    TlmHarness h;
    h.add("SignalRamp", "R", {{"y_0#Value", -1.0}, {"t_start#Value", 0.0}, {"t_end#Value", 1.0}});
    h.run(0.1, 0.01);
    const auto y = h.series("R#out#Value");
    EXPECT_EQ(y[0], -1.0);
    EXPECT_REL_NEAR(y[5], -1.0 + 0.05, 1e-12);
}

// t_end <= t_start: a step at t_start, no division by zero.
TEST(SignalRamp, DegenerateRampIsAStep) {
    TlmHarness h;
    h.add("SignalRamp", "R", {{"t_start#Value", 0.055}, {"t_end#Value", 0.055}});
    h.run(0.1, 0.01);
    const auto y = h.series("R#out#Value");
    EXPECT_EQ(y[5], 0.0);
    EXPECT_EQ(y[6], 1.0);
}
