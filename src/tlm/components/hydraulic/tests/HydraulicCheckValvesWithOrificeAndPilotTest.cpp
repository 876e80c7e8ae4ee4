// The check valve with a bypass orifice and the pilot-closable check valve between pressure
// sources: the turbulent orifice law q = K sqrt(dp) in the direction the valve lets through.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>

using koppla::testing::TlmHarness;

namespace {
double checkValveFlow(double p1, double p2) {
    TlmHarness h;
    h.add("HydraulicPressureSourceC", "S1", {{"p#Value", p1}});
    h.add("HydraulicPressureSourceC", "S2", {{"p#Value", p2}});
    h.add("HydraulicCheckValveWithOrifice", "V", {{"K_s#Value", 4e-7}, {"K_r#Value", 2e-9}});
    h.connect("S1", "P1", "V", "P1");
    h.connect("V", "P2", "S2", "P1");
    h.run(0.01, 1e-3);
    EXPECT_EQ(h.last("V#P1#Flow"), -h.last("V#P2#Flow"));
    return h.last("V#P2#Flow");
}

TlmHarness& pilotValve(TlmHarness& h, double p1, double p2, double pPilot) {
    h.add("HydraulicPressureSourceC", "S1", {{"p#Value", p1}});
    h.add("HydraulicPressureSourceC", "S2", {{"p#Value", p2}});
    h.add("HydraulicPressureSourceC", "Pilot", {{"p#Value", pPilot}});
    h.add("HydraulicPilotClosableCheckValve", "V", {{"K_s", 4e-7}});
    h.connect("S1", "P1", "V", "P1");
    h.connect("V", "P2", "S2", "P1");
    h.connect("V", "P_PILOT", "Pilot", "P1");
    h.run(0.01, 1e-3);
    return h;
}
} // namespace

// Forward through the check valve, K_s sqrt(p1 - p2); backward only through the orifice,
// -K_r sqrt(p2 - p1).
TEST(HydraulicCheckValveWithOrifice, ForwardAndBackwardCoefficients) {
    EXPECT_REL_NEAR(checkValveFlow(50e5, 10e5), 4e-7 * std::sqrt(40e5), 1e-12);
    EXPECT_REL_NEAR(checkValveFlow(10e5, 50e5), -2e-9 * std::sqrt(40e5), 1e-12);
}

// Open while p1 > p2 + p_pilot (the flow K_s sqrt(p1 - p2), the pilot takes none), held shut
// by a pilot pressure above p1 - p2; the pilot port reads its wave.
TEST(HydraulicPilotClosableCheckValve, PilotHoldsItClosed) {
    {
        TlmHarness h;
        pilotValve(h, 50e5, 10e5, 20e5);
        EXPECT_REL_NEAR(h.last("V#P2#Flow"), 4e-7 * std::sqrt(40e5), 1e-12);
        EXPECT_EQ(h.last("V#x#Value"), 1.0);
        EXPECT_EQ(h.last("V#P_PILOT#Pressure"), 20e5);
    }
    {
        TlmHarness h;
        pilotValve(h, 50e5, 10e5, 45e5);
        EXPECT_EQ(h.last("V#P2#Flow"), 0.0);
        EXPECT_EQ(h.last("V#x#Value"), 0.0);
        EXPECT_EQ(h.last("V#P1#Pressure"), 50e5);
    }
    {
        TlmHarness h;
        pilotValve(h, 10e5, 50e5, 0.0); // backward: a check valve
        EXPECT_EQ(h.last("V#P2#Flow"), 0.0);
    }
}
