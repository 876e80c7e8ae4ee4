// HydraulicPistonMkload against the static balance of its load spring, the steady speed with
// viscous and dry friction, and its volume balance.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

namespace {
// Pressure sources on both chambers (Zc = 0) and a force source F on the rod.
void piston(TlmHarness& h, double p1, double p2, double F,
            std::initializer_list<std::pair<const char*, double>> values) {
    h.add("HydraulicPressureSourceC", "S1", {{"p#Value", p1}, {"P1#Pressure", p1}});
    h.add("HydraulicPressureSourceC", "S2", {{"p#Value", p2}, {"P1#Pressure", p2}});
    auto& c = h.add("HydraulicPistonMkload", "P");
    for (const auto& [key, value] : values) c.setValue(key, value);
    h.add("MechanicForceTransformer", "F", {{"F#Value", F}, {"P1#Force", F}});
    h.connect("S1", "P1", "P", "P1");
    h.connect("P", "P2", "S2", "P1");
    h.connect("P", "Pmp", "F", "P1");
}
} // namespace

// At rest the forces balance: kL x + (bL + bp) v = A1 p1 - A2 p2 - F (no dry friction), the flows
// are q1 = -A1 v - Cip (p1 - p2), q2 = A2 v + Cip (p1 - p2), and the position stands still. As in
// Hopsan, v is not zero there: the position and the speed are separate bilinear filters (x from
// the force with the damping as an input, v from the force with the spring as an input), so the
// rest state keeps the constant offset between dx/dt and v that the start transient left.
TEST(HydraulicPistonMkload, SpringBalance) {
    TlmHarness h;
    const double A1 = 1e-3, A2 = 0.6e-3, p1 = 50e5, p2 = 10e5, F = 1000.0, kL = 1e5, Cip = 1e-12;
    const double bL = 4000.0;
    piston(h, p1, p2, F,
           {{"A1#Value", A1},
            {"A2#Value", A2},
            {"kL#Value", kL},
            {"bL#Value", bL},
            {"mL#Value", 100.0},
            {"fc#Value", 0.0},
            {"Cip#Value", Cip}});
    h.run(2.0, 1e-4, 11);
    const double x = h.last("P#Pmp#Position"), v = h.last("P#Pmp#Velocity");
    EXPECT_REL_NEAR(kL * x + bL * v, A1 * p1 - A2 * p2 - F, 1e-9);
    const auto xs = h.series("P#Pmp#Position");
    EXPECT_REL_NEAR(xs[xs.size() - 2], x, 1e-9);            // at rest
    EXPECT_REL_NEAR(x, (A1 * p1 - A2 * p2 - F) / kL, 3e-3); // the offset: 0.2 % here
    EXPECT_REL_NEAR(h.last("P#P1#Flow"), -A1 * v - Cip * (p1 - p2), 1e-9);
    EXPECT_REL_NEAR(h.last("P#P2#Flow"), A2 * v + Cip * (p1 - p2), 1e-9);
    EXPECT_EQ(h.last("P#Pmp#Force"), F);
}

// Without a spring the piston reaches the speed where viscous and dry friction take the net
// force: (bL + bp) v + fc = A1 p1 - A2 p2 - F, and the flows are the swept volumes q1 = -A1 v,
// q2 = A2 v. (The position advances at v plus the constant offset of the start, 0.3 % here.)
TEST(HydraulicPistonMkload, SteadySpeedWithDryFriction) {
    TlmHarness h;
    const double A1 = 1e-3, A2 = 0.6e-3, p1 = 50e5, p2 = 10e5, F = 1000.0, fc = 200.0;
    const double bL = 4000.0, bp = 1000.0;
    piston(h, p1, p2, F,
           {{"A1#Value", A1},
            {"A2#Value", A2},
            {"bL#Value", bL},
            {"bp#Value", bp},
            {"mL#Value", 100.0},
            {"fc#Value", fc},
            {"xmax#Value", 100.0}});
    h.run(1.0, 1e-4, 11);
    const double v = (A1 * p1 - A2 * p2 - F - fc) / (bL + bp);
    EXPECT_REL_NEAR(h.last("P#Pmp#Velocity"), v, 1e-6);
    EXPECT_REL_NEAR(h.last("P#P1#Flow"), -A1 * v, 1e-6);
    EXPECT_REL_NEAR(h.last("P#P2#Flow"), A2 * v, 1e-6);
    const auto xs = h.series("P#Pmp#Position");
    EXPECT_REL_NEAR((xs[10] - xs[9]) / 0.1, v, 5e-3);
}

// A stroke limit holds the piston: x = xmax, v ~ 0 (Hopsan's 1e-9 derivative).
TEST(HydraulicPistonMkload, StrokeLimit) {
    TlmHarness h;
    piston(h, 100e5, 1e5, 0.0, {{"xmax#Value", 0.1}, {"bL#Value", 1000.0}, {"mL#Value", 10.0}});
    h.run(1.0, 1e-4, 11);
    EXPECT_REL_NEAR(h.last("P#Pmp#Position"), 0.1, 1e-9);
    EXPECT_NEAR(h.last("P#Pmp#Velocity"), 0.0, 1e-6);
}
