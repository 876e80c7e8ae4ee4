#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

// Two flow sources on a closed volume: continuity V/Beta_e dp/dt = q1 + q2, so the mean pressure
// rises by Beta_e (q1 + q2) dt_total / V = Beta_e dV/V. (In the TLM volume the sum c1 + c2 grows by
// exactly 2 Beta_e/V dt (q1 + q2) per step, so this holds to rounding.)
TEST(HydraulicFlowSourceQ, FlowIntoVolumeRaisesPressure) {
    TlmHarness h;
    const double V = 1e-3, betaE = 1e9, q1 = 1e-4, q2 = -2e-5;
    h.add("HydraulicFlowSourceQ", "Q1", {{"q#Value", q1}});
    h.add("HydraulicFlowSourceQ", "Q2", {{"q#Value", q2}});
    h.add("HydraulicVolume", "V", {{"V", V}, {"Beta_e", betaE}});
    h.connect("Q1", "P1", "V", "P1");
    h.connect("Q2", "P1", "V", "P2");
    h.run(0.05, 1e-4);
    const auto p1 = h.series("V#P1#Pressure");
    const auto p2 = h.series("V#P2#Pressure");
    const auto& t = h.time();
    const std::size_t i = 100, j = t.size() - 1; // t = 0.01 and 0.05
    const double rise = 0.5 * (p1[j] + p2[j]) - 0.5 * (p1[i] + p2[i]);
    EXPECT_REL_NEAR(rise, betaE * (q1 + q2) * (t[j] - t[i]) / V, 1e-9); // 3.2 MPa
    EXPECT_REL_NEAR(h.last("Q1#P1#Flow"), q1, 1e-15);
    EXPECT_REL_NEAR(h.last("Q2#P1#Flow"), q2, 1e-15);
}

// Drawing from a closed volume: the pressure at the source port would go negative; it is held at
// zero while the set flow is kept.
TEST(HydraulicFlowSourceQ, PressureNeverNegative) {
    TlmHarness h;
    h.add("HydraulicFlowSourceQ", "Q", {{"q#Value", -1e-3}});
    h.add("HydraulicFlowSourceQ", "Closed", {{"q#Value", 0.0}});
    h.add("HydraulicVolume", "V", {{"V", 1e-3}, {"Beta_e", 1e9}});
    h.connect("Q", "P1", "V", "P1");
    h.connect("Closed", "P1", "V", "P2");
    // 1e5 Pa is gone after 1e5 * V/(Beta_e q) = 1e-4 s.
    h.run(0.01, 1e-5);
    for (double p : h.series("Q#P1#Pressure")) EXPECT_GE(p, 0.0);
    EXPECT_EQ(h.last("Q#P1#Pressure"), 0.0);
    EXPECT_REL_NEAR(h.last("Q#P1#Flow"), -1e-3, 1e-15);
}
