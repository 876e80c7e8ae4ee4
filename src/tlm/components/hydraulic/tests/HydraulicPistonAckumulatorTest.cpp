// The piston accumulator against its polytropic equilibrium, the preload and the oil balance.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>

using koppla::testing::TlmHarness;

namespace {
// A pressure source ps (C, Zc = 0) on the accumulator; the flow into it integrated.
void charge(TlmHarness& h, double ps) {
    h.add("HydraulicPressureSourceC", "S", {{"p#Value", ps}});
    h.add("HydraulicPistonAckumulator", "A", {{"Bp#Value", 200.0}});
    h.add("HydraulicFlowSensor", "Q");
    h.add("SignalIntegrator2", "I");
    h.connect("S", "P1", "A", "P1");
    h.connect("Q", "P1", "A", "P1");
    h.connect("Q", "out", "I", "in");
}
} // namespace

// Charged at ps above the preload p0, the piston settles where the gas pressure equals ps:
// p0 (SL/(SL - x))^kappa = ps, so Va = Ap SL (p0/ps)^(1/kappa) (polytropic compression from the
// full gas volume Ap SL); the oil taken in is Ap x (volume balance: the integral of the flow).
TEST(HydraulicPistonAckumulator, PolytropicEquilibriumAndOilBalance) {
    TlmHarness h;
    const double ps = 2e7, p0 = 1e7, kappa = 1.2, Ap = 0.001, SL = 0.5;
    charge(h, ps);
    h.run(1.0, 1e-5, 11);
    const double Va = Ap * SL * std::pow(p0 / ps, 1.0 / kappa);
    EXPECT_REL_NEAR(h.last("A#Va#Value"), Va, 1e-6);
    EXPECT_REL_NEAR(h.last("A#pa#Value"), ps, 1e-6);
    EXPECT_REL_NEAR(h.last("A#xmp#Value"), SL - Va / Ap, 1e-6);
    EXPECT_NEAR(h.last("A#vmp#Value"), 0.0, 1e-6);
    // q1 = -Ap v is positive out of the accumulator: its integral is minus the oil taken in. Only
    // to 2e-3: Hopsan's generated code starts the position's filter as if the start force had acted
    // in the steps before, so x is not exactly the trapezoidal integral of v (0.11 % here, the
    // same in Hopsan; see the note).
    EXPECT_REL_NEAR(-h.last("I#out#Value"), Ap * h.last("A#xmp#Value"), 2e-3);
}

// Below the preload the piston stays on its stop (x = 0): the gas at p0, no flow.
TEST(HydraulicPistonAckumulator, BelowThePreloadThePistonRests) {
    TlmHarness h;
    charge(h, 0.5e7);
    h.run(0.2, 1e-5, 11);
    EXPECT_NEAR(h.last("A#xmp#Value"), 0.0, 1e-12);
    EXPECT_REL_NEAR(h.last("A#pa#Value"), 1e7, 1e-12);
    EXPECT_NEAR(h.last("A#P1#Flow"), 0.0, 1e-12);
    EXPECT_REL_NEAR(h.last("A#P1#Pressure"), 0.5e7, 1e-12);
}
