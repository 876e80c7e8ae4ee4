#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// The pulse is tested at mid-step, t + dt/2 in [t_start, t_end): with dt = 0.01, t_start = 0.1 and
// t_end = 0.2 exactly the samples 10..19 are high, whatever the rounding of the accumulated time.
TEST(SignalPulse, HighBetweenStartAndEnd) {
    TlmHarness h;
    h.add("SignalPulse", "P",
          {{"y_0#Value", -1.0}, {"y_A#Value", 3.0}, {"t_start#Value", 0.1}, {"t_end#Value", 0.2}});
    h.run(0.3, 0.01);
    const auto y = h.series("P#out#Value");
    ASSERT_EQ(y.size(), 31u);
    for (std::size_t i = 0; i < y.size(); ++i)
        EXPECT_EQ(y[i], i >= 10 && i < 20 ? 2.0 : -1.0) << "sample " << i;
}

// The start value is y_0 even if the pulse covers the start time.
TEST(SignalPulse, StartsAtBaseValue) {
    TlmHarness h;
    h.add("SignalPulse", "P", {{"y_0#Value", 0.5}, {"t_start#Value", 0.0}, {"t_end#Value", 0.05}});
    h.run(0.1, 0.01);
    const auto y = h.series("P#out#Value");
    EXPECT_EQ(y[0], 0.5);
    EXPECT_EQ(y[1], 1.5);
    EXPECT_EQ(y[4], 1.5);
    EXPECT_EQ(y[5], 0.5); // 0.05 + 0.005 >= t_end
}
