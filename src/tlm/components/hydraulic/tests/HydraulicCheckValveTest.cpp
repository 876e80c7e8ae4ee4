#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>

using koppla::testing::TlmHarness;

namespace {
constexpr double kKs = 5e-7;

// C-type pressure sources (Zc = 0) on both sides; a negative pressure makes its port cavitate.
void build(TlmHarness& h, double p1, double p2) {
    h.add("HydraulicPressureSourceC", "S1", {{"p#Value", p1}});
    h.add("HydraulicPressureSourceC", "S2", {{"p#Value", p2}});
    h.add("HydraulicCheckValve", "CV", {{"K_s#Value", kKs}});
    h.connect("S1", "P1", "CV", "P1");
    h.connect("CV", "P2", "S2", "P1");
}
} // namespace

// p1 > p2: open, a turbulent restriction q = Ks sqrt(p1 - p2) (exact between Zc = 0 ports).
TEST(HydraulicCheckValve, OpensForPositivePressureDrop) {
    TlmHarness h;
    build(h, 50e5, 10e5);
    h.run(0.01, 1e-3);
    EXPECT_REL_NEAR(h.last("CV#P2#Flow"), kKs * std::sqrt(40e5), 1e-12);
    EXPECT_REL_NEAR(h.last("CV#P1#Flow"), -kKs * std::sqrt(40e5), 1e-12);
    EXPECT_EQ(h.last("CV#x#Value"), 1.0);
}

// p1 < p2: closed, no flow; each port keeps the pressure of its source.
TEST(HydraulicCheckValve, ClosedForNegativePressureDrop) {
    TlmHarness h;
    build(h, 10e5, 50e5);
    h.run(0.01, 1e-3);
    EXPECT_EQ(h.last("CV#P2#Flow"), 0.0);
    EXPECT_EQ(h.last("CV#x#Value"), 0.0);
    EXPECT_REL_NEAR(h.last("CV#P1#Pressure"), 10e5, 1e-15);
    EXPECT_REL_NEAR(h.last("CV#P2#Pressure"), 50e5, 1e-15);
}

// Outlet wave at -1 bar: open, q = Ks sqrt(11 bar) gives p2 < 0, so P2 cavitates (c2 = Zc2 = 0)
// and the flow is solved again against zero pressure, q = Ks sqrt(10 bar).
TEST(HydraulicCheckValve, CavitatingOutlet) {
    TlmHarness h;
    build(h, 10e5, -1e5);
    h.run(0.01, 1e-3);
    EXPECT_REL_NEAR(h.last("CV#P2#Flow"), kKs * std::sqrt(10e5), 1e-12);
    EXPECT_EQ(h.last("CV#P2#Pressure"), 0.0);
    EXPECT_REL_NEAR(h.last("CV#P1#Pressure"), 10e5, 1e-15);
    EXPECT_EQ(h.last("CV#x#Value"), 1.0);
}

// Inlet wave at -1 bar: closed; the inlet pressure is held at zero instead of -1 bar.
TEST(HydraulicCheckValve, CavitatingInletStaysClosed) {
    TlmHarness h;
    build(h, -1e5, 10e5);
    h.run(0.01, 1e-3);
    EXPECT_EQ(h.last("CV#P2#Flow"), 0.0);
    EXPECT_EQ(h.last("CV#P1#Pressure"), 0.0);
    EXPECT_EQ(h.last("CV#x#Value"), 0.0);
}
