#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <algorithm>

using koppla::testing::TlmHarness;

// out = min(max(in, y_lower), y_upper) for a ramp from -2 to 2 through limits [-0.5, 1].
TEST(SignalSaturation, ClampsARamp) {
    TlmHarness h;
    h.add("SignalRamp", "R",
          {{"y_0#Value", -2.0}, {"y_A#Value", 4.0}, {"t_start#Value", 0.0}, {"t_end#Value", 1.0}});
    h.add("SignalSaturation", "S", {{"y_upper#Value", 1.0}, {"y_lower#Value", -0.5}});
    h.connect("R", "out", "S", "in");
    h.run(1.0, 0.01);
    const auto u = h.series("R#out#Value");
    const auto y = h.series("S#out#Value");
    for (std::size_t i = 0; i < y.size(); ++i) {
        const double t = 0.01 * double(i);
        const double in = i == 0 ? -2.0 : std::min(-2.0 + 4.0 * t, 2.0);
        EXPECT_REL_NEAR_FLOOR(u[i], in, 1e-12, 1.0);
        EXPECT_REL_NEAR_FLOOR(y[i], std::clamp(in, -0.5, 1.0), 1e-12, 1.0) << "t = " << t;
    }
}

// Default limits [-1, 1]: above, below and inside.
TEST(SignalSaturation, DefaultLimits) {
    TlmHarness h;
    h.add("SignalSaturation", "Hi", {{"in#Value", 2.0}});
    h.add("SignalSaturation", "Lo", {{"in#Value", -3.0}});
    h.add("SignalSaturation", "In", {{"in#Value", 0.3}});
    h.run(0.02, 0.01);
    EXPECT_EQ(h.series("Hi#out#Value")[0], 1.0);
    EXPECT_EQ(h.last("Hi#out#Value"), 1.0);
    EXPECT_EQ(h.last("Lo#out#Value"), -1.0);
    EXPECT_EQ(h.last("In#out#Value"), 0.3);
}
