#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// Feed-forward: ramp u(t) = t -> delay -> gain (k = 1). The reader of the delay sees the input
// of the previous step: G(t_n) = u(t_{n-1}) = t_n - dt.
TEST(SignalUnitDelay, ReaderSeesThePreviousStep) {
    TlmHarness h;
    h.add("SignalRamp", "R", {{"t_start#Value", 0.0}, {"t_end#Value", 10.0}, {"y_A#Value", 10.0}});
    h.add("SignalUnitDelay", "D");
    h.add("SignalGain", "G");
    h.connect("R", "out", "D", "in");
    h.connect("D", "out", "G", "in");
    h.run(0.1, 0.01);
    const auto g = h.series("G#out#Value");
    ASSERT_EQ(g.size(), 11u);
    for (std::size_t n = 1; n < g.size(); ++n)
        EXPECT_REL_NEAR_FLOOR(g[n], 0.01 * double(n - 1), 1e-12, 1.0) << "n = " << n;
}

// Unconnected input: out holds the input constant.
TEST(SignalUnitDelay, ConstantInput) {
    TlmHarness h;
    h.add("SignalUnitDelay", "D", {{"in#Value", 3.0}});
    h.run(0.05, 0.01);
    EXPECT_EQ(h.last("D#out#Value"), 3.0);
}
