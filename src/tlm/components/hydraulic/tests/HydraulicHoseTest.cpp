#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <numbers>

using koppla::testing::TlmHarness;

namespace {
constexpr double kRho = 870.0, kEta = 0.03, kD = 0.01, kL = 2.0, kP2 = 10e5;
constexpr double kPi = std::numbers::pi;

// A steady flow Q pushed into P1 of the hose, P2 held at 10 bar by a Q-type pressure source.
void build(TlmHarness& h, double Q) {
    h.add("HydraulicFlowSourceQ", "Q", {{"q#Value", Q}});
    h.add("HydraulicHose", "H",
          {{"rho#Value", kRho}, {"eta#Value", kEta}, {"d#Value", kD}, {"l#Value", kL}});
    h.add("HydraulicPressureSourceQ", "S", {{"p#Value", kP2}});
    h.connect("Q", "P1", "H", "P1");
    h.connect("H", "P2", "S", "P1");
}

double reynolds(double Q) {
    return 4.0 * kRho * Q / (kPi * kD * kEta);
}
} // namespace

// Laminar (Re = 369): once the waves have died out (by 4 s, to ~1e-10) the pressure drop is
// Hagen-Poiseuille, dp = 128 eta l Q/(pi d^4) = 24.4 kPa.
TEST(HydraulicHose, LaminarSteadyPressureDrop) {
    const double Q = 1e-4;
    ASSERT_LT(reynolds(Q), 2300.0);
    TlmHarness h;
    build(h, Q);
    h.run(4.0, 1e-4, 401);
    const double dp = 128.0 * kEta * kL * Q / (kPi * std::pow(kD, 4));
    EXPECT_REL_NEAR(h.last("H#P1#Pressure") - kP2, dp, 1e-6);
    EXPECT_REL_NEAR(h.last("H#P2#Pressure"), kP2, 1e-15);
    EXPECT_REL_NEAR(h.last("H#P2#Flow"), -Q, 1e-6); // what enters at P1 leaves at P2
}

// Turbulent (Re = 3693): Darcy-Weisbach with the Blasius friction factor, Fanning
// F = 0.079 Re^-1/4, dp = 4 F (l/d) rho v^2/2 = 32 rho F l Q^2/(pi^2 d^5).
TEST(HydraulicHose, TurbulentSteadyPressureDrop) {
    const double Q = 1e-3;
    ASSERT_GT(reynolds(Q), 2300.0);
    TlmHarness h;
    build(h, Q);
    h.run(4.0, 1e-4, 401);
    const double F = 0.079 * std::pow(reynolds(Q), -0.25);
    const double dp = 32.0 * kRho * F * kL * Q * Q / (kPi * kPi * std::pow(kD, 5));
    EXPECT_REL_NEAR(h.last("H#P1#Pressure") - kP2, dp, 1e-6);
    EXPECT_REL_NEAR(h.last("H#P2#Flow"), -Q, 1e-6);
}

// Flow in the other direction: the drop changes sign.
TEST(HydraulicHose, ReversedFlow) {
    const double Q = -1e-4;
    TlmHarness h;
    build(h, Q);
    h.run(4.0, 1e-4, 401);
    const double dp = 128.0 * kEta * kL * Q / (kPi * std::pow(kD, 4));
    EXPECT_REL_NEAR(h.last("H#P1#Pressure") - kP2, dp, 1e-6);
}

TEST(HydraulicHose, RejectsBadParameters) {
    for (auto [key, value] : {std::pair{"d#Value", 0.0},
                              {"l#Value", -1.0},
                              {"rho#Value", 0.0},
                              {"eta#Value", 0.0},
                              {"eta_w", 0.0},
                              {"beta_e", 0.0}}) {
        TlmHarness h;
        build(h, 1e-4);
        h.system().find("H")->setValue(key, value);
        EXPECT_THROW(h.run(0.01, 1e-4), koppla::Error) << key;
    }
}

// initialize() resets the wave buffers, filters and friction states: a second run repeats the
// first.
TEST(HydraulicHose, SecondRunRepeatsTheFirst) {
    TlmHarness h;
    build(h, 1e-3);
    h.run(0.05, 1e-4);
    const auto first = h.series("H#P1#Pressure");
    h.run(0.05, 1e-4);
    EXPECT_EQ(h.series("H#P1#Pressure"), first);
}
