#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include "core/Error.hpp"

#include <cmath>

using koppla::testing::TlmHarness;

namespace {
constexpr double kA = 1e-5, kCq = 0.67, kRho = 870.0;

void buildBetweenTanks(TlmHarness& h, double p1, double p2) {
    h.add("HydraulicTankC", "T1", {{"p", p1}});
    h.add("HydraulicTankC", "T2", {{"p", p2}});
    h.add("HydraulicTurbulentOrifice", "O",
          {{"A#Value", kA}, {"C_q#Value", kCq}, {"rho#Value", kRho}});
    h.connect("T1", "P1", "O", "P1");
    h.connect("O", "P2", "T2", "P1");
}
} // namespace

// Between two tanks (Zc = 0) the TLM root is the orifice law: q = Cq A sqrt(2 dp/rho), signed.
TEST(HydraulicTurbulentOrifice, FlowBetweenTanksBothDirections) {
    const double dp = 40e5;
    const double q = kCq * kA * std::sqrt(2.0 * dp / kRho); // 6.425e-4 m^3/s
    {
        TlmHarness h;
        buildBetweenTanks(h, 50e5, 10e5);
        h.run(0.01, 1e-3);
        EXPECT_REL_NEAR(h.last("O#P2#Flow"), q, 1e-12);
        EXPECT_REL_NEAR(h.last("O#P1#Flow"), -q, 1e-12);
        EXPECT_REL_NEAR(h.last("O#P1#Pressure"), 50e5, 1e-15);
        // initialize() already solves the orifice, so the flow is there at t = 0.
        EXPECT_REL_NEAR(h.series("O#P2#Flow").front(), q, 1e-12);
    }
    {
        TlmHarness h;
        buildBetweenTanks(h, 10e5, 50e5);
        h.run(0.01, 1e-3);
        EXPECT_REL_NEAR(h.last("O#P2#Flow"), -q, 1e-12);
        EXPECT_REL_NEAR(h.last("O#P1#Flow"), q, 1e-12);
    }
}

// A port whose wave is negative (here a source at -1 bar) cavitates: it is held at p = 0
// (c = Zc = 0) and the flow is solved again, q2 = -Ks sqrt(c2 - 0), from the other side into it.
TEST(HydraulicTurbulentOrifice, CavitatingPortHeldAtZeroPressure) {
    TlmHarness h;
    h.add("HydraulicPressureSourceC", "S", {{"p#Value", -1e5}});
    h.add("HydraulicTankC", "T", {{"p", 10e5}});
    h.add("HydraulicTurbulentOrifice", "O",
          {{"A#Value", kA}, {"C_q#Value", kCq}, {"rho#Value", kRho}});
    h.connect("S", "P1", "O", "P1");
    h.connect("O", "P2", "T", "P1");
    h.run(0.01, 1e-3);
    const double Ks = kCq * kA * std::sqrt(2.0 / kRho);
    EXPECT_EQ(h.last("O#P1#Pressure"), 0.0);
    EXPECT_REL_NEAR(h.last("O#P2#Pressure"), 10e5, 1e-15);
    EXPECT_REL_NEAR(h.last("O#P2#Flow"), -Ks * std::sqrt(10e5), 1e-12);
}

// The area enters as |A| (a negative opening gives the same flow).
TEST(HydraulicTurbulentOrifice, NegativeAreaActsAsItsMagnitude) {
    TlmHarness h;
    buildBetweenTanks(h, 50e5, 10e5);
    h.system().find("O")->setValue("A#Value", -kA);
    h.run(0.01, 1e-3);
    EXPECT_REL_NEAR(h.last("O#P2#Flow"), kCq * kA * std::sqrt(2.0 * 40e5 / kRho), 1e-12);
}

TEST(HydraulicTurbulentOrifice, RejectsNonPositiveDensity) {
    TlmHarness h;
    buildBetweenTanks(h, 50e5, 10e5);
    h.system().find("O")->setValue("rho#Value", 0.0);
    EXPECT_THROW(h.run(0.01, 1e-3), koppla::Error);
}
