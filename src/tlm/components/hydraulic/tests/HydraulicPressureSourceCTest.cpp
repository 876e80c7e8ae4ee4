#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// Source(30 bar) - laminar orifice - tank(1 bar): between two zero-impedance C ports the
// orifice law holds exactly, q = Kc (p_s - p_t), and the source port sits at the set pressure.
TEST(HydraulicPressureSourceC, DrivesOrificeIntoTank) {
    TlmHarness h;
    h.add("HydraulicPressureSourceC", "S", {{"p#Value", 30e5}});
    h.add("HydraulicLaminarOrifice", "O", {{"Kc#Value", 2e-11}});
    h.add("HydraulicTankC", "T");
    h.connect("S", "P1", "O", "P1");
    h.connect("O", "P2", "T", "P1");
    h.run(0.01, 1e-3);
    EXPECT_REL_NEAR(h.last("O#P2#Flow"), 2e-11 * (30e5 - 1e5), 1e-12);
    for (double p : h.series("S#P1#Pressure")) EXPECT_REL_NEAR(p, 30e5, 1e-15);
    EXPECT_REL_NEAR(h.last("S#P1#WaveVariable"), 30e5, 1e-15);
    EXPECT_EQ(h.last("S#P1#CharImpedance"), 0.0);
}

// A connected set pressure is followed in the same step (S runs before C, C before Q).
TEST(HydraulicPressureSourceC, FollowsSignalInput) {
    TlmHarness h;
    h.add("SignalStep", "Step",
          {{"y_0#Value", 10e5}, {"y_A#Value", 20e5}, {"t_step#Value", 0.0055}});
    h.add("HydraulicPressureSourceC", "S");
    h.add("HydraulicLaminarOrifice", "O", {{"Kc#Value", 1e-11}});
    h.add("HydraulicTankC", "T");
    h.connect("Step", "out", "S", "p");
    h.connect("S", "P1", "O", "P1");
    h.connect("O", "P2", "T", "P1");
    h.run(0.01, 1e-3);
    const auto q = h.series("O#P2#Flow");
    const auto& t = h.time();
    for (std::size_t i = 1; i < t.size(); ++i) {
        const double pS = t[i] < 0.0055 ? 10e5 : 30e5;
        EXPECT_REL_NEAR(q[i], 1e-11 * (pS - 1e5), 1e-12) << "t = " << t[i];
    }
}
