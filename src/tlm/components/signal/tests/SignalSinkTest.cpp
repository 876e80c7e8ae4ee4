#include "TlmHarness.hpp"

using koppla::testing::TlmHarness;

// A sink computes nothing and changes nothing: the signals it shows are what their writers wrote,
// and a sink with nothing connected runs.
TEST(SignalSink, ShowsSignalsWithoutChangingThem) {
    TlmHarness h;
    h.add("SignalStep", "A", {{"y_0#Value", 1.0}, {"y_A#Value", 1.0}, {"t_step#Value", 0.05}});
    h.add("SignalStep", "B", {{"y_0#Value", -4.0}, {"y_A#Value", 0.0}});
    h.add("SignalSink", "Scope");
    h.connect("A", "out", "Scope", "in");
    h.connect("B", "out", "Scope", "in");
    h.connect("B", "out", "Scope", "in_right");
    h.run(0.1, 0.01);
    EXPECT_EQ(h.last("A#out#Value"), 2.0);
    EXPECT_EQ(h.last("B#out#Value"), -4.0);
}

TEST(SignalSink, UnconnectedSinkRuns) {
    TlmHarness h;
    h.add("SignalSink", "Scope");
    EXPECT_NO_THROW(h.run(0.01, 1e-3));
}
