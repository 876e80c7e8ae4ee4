#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// One source (20 bar) feeding two orifices into tanks at 1 and 5 bar: every connection of the
// multiport is a zero-impedance port at the set pressure, so q_i = Kc_i (p - p_tank,i).
TEST(HydraulicMultiPressureSourceC, FeedsEveryConnection) {
    TlmHarness h;
    h.add("HydraulicMultiPressureSourceC", "S", {{"p#Value", 20e5}});
    h.add("HydraulicLaminarOrifice", "O1", {{"Kc#Value", 1e-11}});
    h.add("HydraulicLaminarOrifice", "O2", {{"Kc#Value", 3e-11}});
    h.add("HydraulicTankC", "T1", {{"p", 1e5}});
    h.add("HydraulicTankC", "T2", {{"p", 5e5}});
    h.connect("S", "MP", "O1", "P1");
    h.connect("S", "MP", "O2", "P1");
    h.connect("O1", "P2", "T1", "P1");
    h.connect("O2", "P2", "T2", "P1");
    h.run(0.01, 1e-3);
    EXPECT_REL_NEAR(h.last("O1#P2#Flow"), 1e-11 * 19e5, 1e-12);
    EXPECT_REL_NEAR(h.last("O2#P2#Flow"), 3e-11 * 15e5, 1e-12);
    // The set pressure overrides the start pressure already at t = 0.
    EXPECT_REL_NEAR(h.series("O1#P1#Pressure").front(), 20e5, 1e-15);
    EXPECT_REL_NEAR(h.last("O2#P1#Pressure"), 20e5, 1e-15);
    EXPECT_EQ(h.last("O2#P1#CharImpedance"), 0.0);
}
