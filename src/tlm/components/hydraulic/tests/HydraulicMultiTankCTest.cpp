#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// Two sources (30 and 10 bar) draining through orifices into one tank at 2 bar: each
// connection is a zero-impedance port at the tank pressure, q_i = Kc (p_i - p_tank).
TEST(HydraulicMultiTankC, TakesFlowFromEveryConnection) {
    TlmHarness h;
    const double Kc = 2e-11;
    h.add("HydraulicPressureSourceC", "S1", {{"p#Value", 30e5}});
    h.add("HydraulicPressureSourceC", "S2", {{"p#Value", 10e5}});
    h.add("HydraulicLaminarOrifice", "O1", {{"Kc#Value", Kc}});
    h.add("HydraulicLaminarOrifice", "O2", {{"Kc#Value", Kc}});
    h.add("HydraulicMultiTankC", "T", {{"p", 2e5}});
    h.connect("S1", "P1", "O1", "P1");
    h.connect("S2", "P1", "O2", "P1");
    h.connect("O1", "P2", "T", "MP");
    h.connect("O2", "P2", "T", "MP");
    h.run(0.01, 1e-3);
    EXPECT_REL_NEAR(h.last("O1#P2#Flow"), Kc * 28e5, 1e-12);
    EXPECT_REL_NEAR(h.last("O2#P2#Flow"), Kc * 8e5, 1e-12);
    EXPECT_REL_NEAR(h.series("O1#P2#Pressure").front(), 2e5, 1e-15);
    EXPECT_REL_NEAR(h.last("O2#P2#Pressure"), 2e5, 1e-15);
}
