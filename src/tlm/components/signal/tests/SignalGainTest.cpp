#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// out = k in, also in the first sample (the output is computed in initialize()).
TEST(SignalGain, ScalesItsInput) {
    TlmHarness h;
    h.add("SignalGain", "G", {{"in#Value", 3.0}, {"k#Value", -2.0}});
    h.add("SignalGain", "One", {{"in#Value", 4.0}}); // default k = 1
    h.run(0.05, 0.01);
    for (double y : h.series("G#out#Value")) EXPECT_EQ(y, -6.0);
    for (double y : h.series("One#out#Value")) EXPECT_EQ(y, 4.0);
}

// A connected gain factor: out = k(t) in with k a ramp from 0 to 1 over [0, 1].
TEST(SignalGain, ConnectedGainFactor) {
    TlmHarness h;
    h.add("SignalRamp", "K", {{"t_start#Value", 0.0}, {"t_end#Value", 1.0}});
    h.add("SignalGain", "G", {{"in#Value", 5.0}});
    h.connect("K", "out", "G", "k");
    h.run(0.5, 0.1);
    EXPECT_REL_NEAR(h.last("G#out#Value"), 5.0 * 0.5, 1e-12);
}
