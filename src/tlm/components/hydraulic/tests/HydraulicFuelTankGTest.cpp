// The fuel tank against its mass balance and the hydrostatic pressure of the fuel left.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

namespace {
constexpr double kRho = 700.0, kP0 = 1e5, kHf = 5.0, kG = 9.82, kM0 = 1000.0, kMmax = 1000.0;
}

// Drawing a constant flow q: the consumed mass is rho |q| (t - dt/2), the trapezoid of a flow that
// is zero at the start (the tank initialises before the flow source writes) and q from the first
// step on (the source writes it in its initialisation); the port pressure is
// p0 + gx rho hf m/m_max for the mass m = massfuel0 - consumed.
TEST(HydraulicFuelTankG, MassBalanceAndHead) {
    TlmHarness h;
    const double q = -1e-3, dt = 1e-3, T = 2.0;
    h.add("HydraulicFuelTankG", "T");
    h.add("HydraulicFlowSourceQ", "Q", {{"q#Value", q}});
    h.connect("T", "PT", "Q", "P1");
    h.run(T, dt, 11);
    const double consumed = kRho * -q * (T - 0.5 * dt);
    EXPECT_REL_NEAR(h.last("T#consfuel#Value"), consumed, 1e-9);
    EXPECT_REL_NEAR(h.last("T#massfuel#Value"), kM0 - consumed, 1e-12);
    EXPECT_REL_NEAR(h.last("Q#P1#Pressure"), kP0 + kG * kRho * kHf * (kM0 - consumed) / kMmax,
                    1e-12);
}

// Emptied, the tank gives no pressure (and the consumed mass stops at massfuel0 + 0.0001).
TEST(HydraulicFuelTankG, EmptyTankHasNoPressure) {
    TlmHarness h;
    h.add("HydraulicFuelTankG", "T", {{"massfuel0#Value", 1.0}});
    h.add("HydraulicFlowSourceQ", "Q", {{"q#Value", -1e-3}});
    h.connect("T", "PT", "Q", "P1");
    h.run(3.0, 1e-3, 11);
    EXPECT_REL_NEAR(h.last("T#consfuel#Value"), 1.0001, 1e-12);
    EXPECT_EQ(h.last("Q#P1#Pressure"), 0.0);
}
