#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// Sensors on both ports of a volume fed by two flow sources read the flows of their nodes.
TEST(HydraulicFlowSensor, ReadsNodeFlow) {
    TlmHarness h;
    h.add("HydraulicFlowSourceQ", "Q1", {{"q#Value", 2e-3}});
    h.add("HydraulicFlowSourceQ", "Q2", {{"q#Value", -5e-4}});
    h.add("HydraulicVolume", "V");
    h.add("HydraulicFlowSensor", "F1");
    h.add("HydraulicFlowSensor", "F2");
    h.connect("Q1", "P1", "V", "P1");
    h.connect("Q2", "P1", "V", "P2");
    h.connect("F1", "P1", "V", "P1");
    h.connect("F2", "P1", "Q2", "P1");
    h.run(0.01, 1e-3);
    EXPECT_REL_NEAR(h.last("F1#out#Value"), 2e-3, 1e-15);
    EXPECT_REL_NEAR(h.last("F2#out#Value"), -5e-4, 1e-15);
}

// Sensors run in the S phase, before the Q components of the same step: a flow step shows in
// the sensor output one time step after it shows in the node.
TEST(HydraulicFlowSensor, LagsOneStepBehindQComponents) {
    TlmHarness h;
    h.add("SignalStep", "Step",
          {{"y_0#Value", 0.0}, {"y_A#Value", 1e-3}, {"t_step#Value", 0.0045}});
    h.add("HydraulicFlowSourceQ", "Q");
    h.add("HydraulicFlowSourceQ", "Closed", {{"q#Value", 0.0}});
    h.add("HydraulicVolume", "V");
    h.add("HydraulicFlowSensor", "F");
    h.connect("Step", "out", "Q", "q");
    h.connect("Q", "P1", "V", "P1");
    h.connect("Closed", "P1", "V", "P2");
    h.connect("F", "P1", "V", "P1");
    h.run(0.01, 1e-3);
    const auto q = h.series("Q#P1#Flow");
    const auto out = h.series("F#out#Value");
    ASSERT_EQ(q.size(), 11u);
    EXPECT_EQ(q[4], 0.0);
    EXPECT_EQ(q[5], 1e-3);
    EXPECT_EQ(out[5], 0.0);
    for (std::size_t i = 1; i < q.size(); ++i) EXPECT_EQ(out[i], q[i - 1]) << i;
}
