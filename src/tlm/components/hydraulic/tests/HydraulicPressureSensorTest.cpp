#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// The sensor outputs the pressure of the node it reads. S components run before C and Q, so the
// output at step n is the node pressure of step n-1 (at t = 0: the start value).
TEST(HydraulicPressureSensor, ReadsTheNodeOneStepLate) {
    TlmHarness h;
    // A closed volume fed by a laminar orifice from a 10 bar tank: its pressure rises every step.
    h.add("HydraulicTankC", "T", {{"p", 10e5}});
    h.add("HydraulicLaminarOrifice", "O", {{"Kc#Value", 1e-10}});
    h.add("HydraulicVolumeMultiPort", "V", {{"V#Value", 1e-3}, {"alpha#Value", 0.0}});
    h.add("HydraulicPressureSensor", "S");
    h.connect("T", "P1", "O", "P1");
    h.connect("O", "P2", "V", "P1");
    h.connect("S", "P1", "O", "P2"); // a read port on the node (a multiport would open a new one)
    h.run(0.01, 1e-4);
    const auto out = h.series("S#out#Value");
    const auto p = h.series("O#P2#Pressure");
    EXPECT_EQ(out[0], 1e5); // the volume's start pressure
    for (std::size_t i = 1; i < out.size(); ++i) EXPECT_EQ(out[i], p[i - 1]) << i;
    EXPECT_GT(p.back(), 1e5);
}

TEST(HydraulicPressureSensor, UnconnectedReadsTheDefault) {
    TlmHarness h;
    h.add("HydraulicPressureSensor", "S");
    h.run(0.001, 1e-4);
    EXPECT_EQ(h.last("S#out#Value"), 1e5); // Hopsan's default node pressure
}
