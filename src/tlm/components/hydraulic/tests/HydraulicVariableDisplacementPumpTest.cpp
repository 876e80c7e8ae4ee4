#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>
#include <numbers>

using koppla::testing::TlmHarness;

namespace {
constexpr double kD = 5e-5, kKcp = 1e-11, kOmega = 100.0;
constexpr double kZLine = 1099511627776.0; // 2^40: c/Zc and Zc (c/Zc) are exact in binary
} // namespace

// Between tanks: q2 = eps D_p omega_p/(2 pi) - K_cp (p2 - p1); eps < 0 reverses the flow.
TEST(HydraulicVariableDisplacementPump, DisplacementFlowMinusLeakage) {
    for (double eps : {0.5, -0.5}) {
        TlmHarness h;
        h.add("HydraulicTankC", "Tin", {{"p", 1e5}});
        h.add("HydraulicTankC", "Tout", {{"p", 100e5}});
        h.add("HydraulicVariableDisplacementPump", "P",
              {{"eps#Value", eps},
               {"omega_p#Value", kOmega},
               {"D_p#Value", kD},
               {"K_cp#Value", kKcp},
               {"a#Value", 1.0}});
        h.connect("Tin", "P1", "P", "P1");
        h.connect("P", "P2", "Tout", "P1");
        h.run(0.01, 1e-3);
        const double q = eps * kD * kOmega / (2.0 * std::numbers::pi) - kKcp * (100e5 - 1e5);
        EXPECT_REL_NEAR(h.last("P#P2#Flow"), q, 1e-12) << "eps = " << eps; // 2.989e-4 / -4.969e-4
        EXPECT_REL_NEAR(h.last("P#P1#Flow"), -q, 1e-12) << "eps = " << eps;
        // The angle continues from its start value: a = a0 + omega t.
        EXPECT_REL_NEAR(h.last("P#a#Value"), 1.0 + kOmega * 0.01, 1e-12);
    }
}

// Suction from a stiff line (c1 = 1e5 Pa, Zc1 = 2^40, closed far end): q2 = c1/Zc1, p1 = 0.
TEST(HydraulicVariableDisplacementPump, FlowLimitedToKeepInletPressurePositive) {
    TlmHarness h;
    h.add("HydraulicTLMlossless", "L", {{"Z_c#Value", kZLine}, {"deltat", 0.1}});
    h.add("HydraulicFlowSourceQ", "Closed", {{"q#Value", 0.0}});
    h.add("HydraulicVariableDisplacementPump", "P", {{"omega_p#Value", kOmega}});
    h.add("HydraulicTankC", "T", {{"p", 1e5}});
    h.connect("Closed", "P1", "L", "P1");
    h.connect("L", "P2", "P", "P1");
    h.connect("P", "P2", "T", "P1");
    h.run(0.15, 1e-3);
    EXPECT_REL_NEAR(h.last("P#P2#Flow"), 1e5 / kZLine, 1e-15);
    EXPECT_EQ(h.last("P#P1#Pressure"), 0.0);
}
