#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// A tank is p = const with Zc = 0: whatever flows through the orifice, the node pressure stays p,
// and the orifice flow is Kc (p1 - p2) exactly (hand calculation).
TEST(HydraulicTankC, HoldsItsPressureWithZeroImpedance) {
    TlmHarness h;
    h.add("HydraulicTankC", "T1", {{"p", 3e6}});
    h.add("HydraulicTankC", "T2", {{"p", 1e5}});
    h.add("HydraulicLaminarOrifice", "O", {{"Kc#Value", 1e-9}});
    h.connect("T1", "P1", "O", "P1");
    h.connect("O", "P2", "T2", "P1");
    h.run(0.01, 1e-3);
    for (double p : h.series("T1#P1#Pressure")) EXPECT_EQ(p, 3e6);
    EXPECT_EQ(h.last("T1#P1#WaveVariable"), 3e6);
    EXPECT_EQ(h.last("T1#P1#CharImpedance"), 0.0);
    EXPECT_REL_NEAR(h.last("T2#P1#Flow"), 1e-9 * (3e6 - 1e5), 1e-14);
}

TEST(HydraulicTankC, PressureIsNotAStartValue) {
    TlmHarness h;
    auto& tank = h.add("HydraulicTankC", "T");
    EXPECT_FALSE(tank.setValue("P1#Pressure", 5e5)); // disabled: the tank writes it itself
    EXPECT_TRUE(tank.setValue("P1#Flow", 0.0));
}
