#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>
#include <numbers>

using koppla::testing::TlmHarness;

namespace {
constexpr double kD = 5e-5, kCl = 1e-12;
constexpr double kZLine = 1099511627776.0; // 2^40: c/Zc and Zc (c/Zc) are exact in binary

void betweenTanks(TlmHarness& h, double n) {
    h.add("HydraulicTankC", "Tin", {{"p", 1e5}});
    h.add("HydraulicTankC", "Tout", {{"p", 100e5}});
    h.add("HydraulicFixedDisplacementPump", "P",
          {{"n_p#Value", n}, {"D_p#Value", kD}, {"C_lp#Value", kCl}});
    h.connect("Tin", "P1", "P", "P1");
    h.connect("P", "P2", "Tout", "P1");
}

// A lossless line of impedance 2^40 closed at its far end: for the first 2 deltat its wave at
// the near end is the start pressure, c = 1e5 Pa.
void addLine(TlmHarness& h) {
    h.add("HydraulicTLMlossless", "L", {{"Z_c#Value", kZLine}, {"deltat", 0.1}});
    h.add("HydraulicFlowSourceQ", "Closed", {{"q#Value", 0.0}});
    h.connect("Closed", "P1", "L", "P1");
}
} // namespace

// Between tanks: q2 = D_p n_p/(2 pi) - C_lp (p2 - p1), both directions of rotation.
TEST(HydraulicFixedDisplacementPump, DisplacementFlowMinusLeakage) {
    for (double n : {250.0, -250.0}) {
        TlmHarness h;
        betweenTanks(h, n);
        h.run(0.01, 1e-3);
        const double q = kD * n / (2.0 * std::numbers::pi) - kCl * (100e5 - 1e5);
        EXPECT_REL_NEAR(h.last("P#P2#Flow"), q, 1e-12) << "n = " << n; // +1.980e-3 / -1.999e-3
        EXPECT_REL_NEAR(h.last("P#P1#Flow"), -q, 1e-12) << "n = " << n;
        EXPECT_REL_NEAR(h.last("P#a#Value"), n * 0.01, 1e-12) << "n = " << n; // angle = n t
    }
}

// Suction from a stiff line: the displacement would pull the inlet below zero, so the flow is
// limited to q2 = c1/Zc1, which puts the inlet at exactly p1 = 0.
TEST(HydraulicFixedDisplacementPump, FlowLimitedToKeepInletPressurePositive) {
    TlmHarness h;
    addLine(h);
    h.add("HydraulicFixedDisplacementPump", "P", {{"n_p#Value", 250.0}, {"D_p#Value", kD}});
    h.add("HydraulicTankC", "T", {{"p", 1e5}});
    h.connect("L", "P2", "P", "P1");
    h.connect("P", "P2", "T", "P1");
    h.run(0.15, 1e-3);
    EXPECT_REL_NEAR(h.last("P#P2#Flow"), 1e5 / kZLine, 1e-15);
    EXPECT_EQ(h.last("P#P1#Pressure"), 0.0);
}

// Reversed: the pump draws from P2 (the line) and the outlet bound q2 >= -c2/Zc2 applies.
TEST(HydraulicFixedDisplacementPump, ReversedFlowLimitedAtP2) {
    TlmHarness h;
    addLine(h);
    h.add("HydraulicFixedDisplacementPump", "P", {{"n_p#Value", -250.0}, {"D_p#Value", kD}});
    h.add("HydraulicTankC", "T", {{"p", 1e5}});
    h.connect("T", "P1", "P", "P1");
    h.connect("P", "P2", "L", "P2");
    h.run(0.15, 1e-3);
    EXPECT_REL_NEAR(h.last("P#P2#Flow"), -1e5 / kZLine, 1e-15);
    EXPECT_EQ(h.last("P#P2#Pressure"), 0.0);
}

// Outlet wave at -1 bar: after the inlet limit (p1 = 0) the outlet is still negative, so P2
// cavitates and the flow is solved again; with the inlet at zero pressure the pump delivers
// nothing forward, and with the outlet at zero it takes nothing back: q = 0, p1 = p2 = 0.
TEST(HydraulicFixedDisplacementPump, CavitationStopsDelivery) {
    TlmHarness h;
    addLine(h);
    h.add("HydraulicFixedDisplacementPump", "P", {{"n_p#Value", 250.0}, {"D_p#Value", kD}});
    h.add("HydraulicPressureSourceC", "S", {{"p#Value", -1e5}});
    h.connect("L", "P2", "P", "P1");
    h.connect("P", "P2", "S", "P1");
    h.run(0.05, 1e-3);
    EXPECT_EQ(h.last("P#P2#Flow"), 0.0);
    EXPECT_EQ(h.last("P#P1#Pressure"), 0.0);
    EXPECT_EQ(h.last("P#P2#Pressure"), 0.0);
}

// The angle output restarts from zero whatever its start value (as Hopsan).
TEST(HydraulicFixedDisplacementPump, AngleStartsAtZero) {
    TlmHarness h;
    betweenTanks(h, 100.0);
    h.system().find("P")->setValue("a#Value", 3.0);
    h.run(0.01, 1e-3);
    EXPECT_EQ(h.series("P#a#Value").front(), 0.0);
    EXPECT_REL_NEAR(h.last("P#a#Value"), 1.0, 1e-12);
}
