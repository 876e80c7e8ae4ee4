#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>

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

// Hopsan's logged output of the delay in a loop: constant 1 -> add -> delay -> gain 0.5 -> add.
// Hopsan sorts the delay before its input's writer (its input does not count as a dependency),
// so out(0) = start value of the add's output node (0) and out(n) = a(n-1) = 2 - 2^-(n-1).
TEST(SignalUnitDelay, LoggedOutputInALoopMatchesHopsan) {
    TlmHarness h;
    h.add("SignalConstant", "C", {{"y#Value", 1.0}});
    h.add("SignalAdd", "A");
    h.add("SignalUnitDelay", "D");
    h.add("SignalGain", "G", {{"k#Value", 0.5}});
    h.connect("C", "y", "A", "in1");
    h.connect("A", "out", "D", "in");
    h.connect("D", "out", "G", "in");
    h.connect("G", "out", "A", "in2");
    h.run(0.1, 0.01);
    const auto d = h.series("D#out#Value");
    EXPECT_EQ(d[0], 0.0);
    for (std::size_t n = 1; n < d.size(); ++n)
        EXPECT_REL_NEAR(d[n], 2.0 - std::pow(2.0, -double(n - 1)), 1e-12) << "n = " << n;
}
