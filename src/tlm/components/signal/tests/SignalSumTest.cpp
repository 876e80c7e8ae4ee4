#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// Three connections on the multiport: 1 + 2 + 4 = 7; nothing connected: 0.
TEST(SignalSum, SumsAllConnections) {
    TlmHarness h;
    h.add("SignalConstant", "C1", {{"y#Value", 1.0}});
    h.add("SignalConstant", "C2", {{"y#Value", 2.0}});
    h.add("SignalConstant", "C4", {{"y#Value", 4.0}});
    h.add("SignalSum", "S");
    h.add("SignalSum", "Empty");
    h.connect("C1", "y", "S", "in");
    h.connect("C2", "y", "S", "in");
    h.connect("C4", "y", "S", "in");
    h.run(0.05, 0.01);
    for (double y : h.series("S#out#Value")) EXPECT_EQ(y, 7.0);
    EXPECT_EQ(h.last("Empty#out#Value"), 0.0);
}

// A time-varying term: ramp t (over [0, 1]) plus 1 gives 1 + t in the same step.
TEST(SignalSum, FollowsItsInputsInTheSameStep) {
    TlmHarness h;
    h.add("SignalRamp", "R", {{"t_start#Value", 0.0}, {"t_end#Value", 1.0}});
    h.add("SignalConstant", "C", {{"y#Value", 1.0}});
    h.add("SignalSum", "S");
    h.connect("R", "out", "S", "in");
    h.connect("C", "y", "S", "in");
    h.run(0.5, 0.1);
    const auto y = h.series("S#out#Value");
    for (std::size_t i = 0; i < y.size(); ++i) EXPECT_REL_NEAR(y[i], 1.0 + 0.1 * double(i), 1e-12);
}
