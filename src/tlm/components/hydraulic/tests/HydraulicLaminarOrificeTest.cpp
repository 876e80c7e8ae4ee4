#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// Between two tanks (Zc = 0) the TLM solution is the orifice law itself: q = Kc (p1 - p2).
TEST(HydraulicLaminarOrifice, FlowBetweenTanks) {
    TlmHarness h;
    h.add("HydraulicTankC", "T1", {{"p", 50e5}});
    h.add("HydraulicTankC", "T2", {{"p", 10e5}});
    h.add("HydraulicLaminarOrifice", "O", {{"Kc#Value", 2e-11}});
    h.connect("T1", "P1", "O", "P1");
    h.connect("O", "P2", "T2", "P1");
    h.run(0.01, 1e-3);
    EXPECT_REL_NEAR(h.last("O#P2#Flow"), 2e-11 * 40e5, 1e-12);
    EXPECT_REL_NEAR(h.last("O#P1#Flow"), -2e-11 * 40e5, 1e-12);
    EXPECT_REL_NEAR(h.last("O#P1#Pressure"), 50e5, 1e-12);
}

// Draining into a 0 Pa tank through a wide orifice: the volume side would go negative; the
// cavitation rule holds it at zero pressure.
TEST(HydraulicLaminarOrifice, CavitationClampsPressureAtZero) {
    TlmHarness h;
    // A large orifice draining a tank at 0 Pa: the upstream volume cannot go below zero.
    h.add("HydraulicTankC", "T", {{"p", 0.0}});
    h.add("HydraulicVolumeMultiPort", "V", {{"V#Value", 1e-6}, {"P1#Pressure", 1e5}, {"alpha#Value", 0.0}});
    h.add("HydraulicLaminarOrifice", "O", {{"Kc#Value", 1e-6}});
    h.connect("V", "P1", "O", "P1");
    h.connect("O", "P2", "T", "P1");
    h.run(0.01, 1e-5);
    for (double p : h.series("O#P1#Pressure")) EXPECT_GE(p, 0.0);
    EXPECT_NEAR(h.last("O#P1#Pressure"), 0.0, 1.0);
}
