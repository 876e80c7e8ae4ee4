#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <algorithm>
#include <cmath>

using koppla::testing::TlmHarness;

namespace {

constexpr double kPnom = 7e6, kKcs = 1e-8, kKcf = 1e-8, kPmax = 200e5;

// The valve between two tanks (Zc = 0): its pressures are the tank pressures.
struct Relief {
    TlmHarness h;
    Relief(double p1, double p2, std::initializer_list<std::pair<const char*, double>> extra = {}) {
        h.add("HydraulicTankC", "T1", {{"p", p1}});
        h.add("HydraulicTankC", "T2", {{"p", p2}});
        auto& v = h.add("HydraulicPressureReliefValve", "V", {{"q_nom", 0.01}, {"p_h#Value", 0.0}});
        for (const auto& [key, value] : extra) v.setValue(key, value);
        h.connect("T1", "P1", "V", "P1");
        h.connect("V", "P2", "T2", "P1");
    }
};

// Steady-state characteristic (Hopsan's note): the opening x0 = q/sqrt(dp) balances spring and
// flow forces, x0 = (p1 - p_max - p_h/2) / (sqrt(pnom)/k_cs + (p1 - p2)/(k_cf sqrt(pnom))) when
// approached from below (the hysteresis band lags by half its width), limited to
// [0, q_nom/sqrt(pnom)]; q = x0 sqrt(p1 - p2).
double steadyFlow(double p1, double p2, double qNom, double pH = 0.0) {
    const double b1 = std::sqrt(kPnom) / kKcs + (p1 - p2) / (kKcf * std::sqrt(kPnom));
    const double x0 = std::clamp((p1 - kPmax - 0.5 * pH) / b1, 0.0, qNom / std::sqrt(kPnom));
    return x0 * std::sqrt(p1 - p2);
}

} // namespace

TEST(HydraulicPressureReliefValve, ClosedBelowCrackingPressure) {
    Relief v(kPmax - 5e5, 1e5);
    v.h.run(0.2, 1e-4);
    for (double q : v.h.series("V#P2#Flow")) EXPECT_EQ(q, 0.0);
    EXPECT_EQ(v.h.last("V#xv#Value"), 0.0);
}

// The pressure-flow characteristic above the cracking pressure (settled after 20 tau).
TEST(HydraulicPressureReliefValve, PressureFlowCharacteristic) {
    for (const double p1 : {201e5, 205e5, 220e5, 260e5}) {
        const double p2 = 2e5;
        Relief v(p1, p2);
        v.h.run(0.2, 1e-4);
        const double q = steadyFlow(p1, p2, 0.01);
        EXPECT_GT(q, 0.0);
        EXPECT_REL_NEAR(v.h.last("V#P2#Flow"), q, 1e-6) << "p1 = " << p1;
        EXPECT_REL_NEAR(v.h.last("V#P1#Flow"), -q, 1e-6);
        EXPECT_REL_NEAR(v.h.last("V#xv#Value"), q / std::sqrt(p1 - p2), 1e-6);
    }
}

// Fully open, the valve passes q_nom at a pressure drop of pnom = 70 bar.
TEST(HydraulicPressureReliefValve, FullyOpenPassesQnomAtPnom) {
    const double p2 = 1e5, p1 = p2 + kPnom, qNom = 1e-5;
    Relief v(p1, p2, {{"q_nom", qNom}, {"p_max#Value", 10e5}});
    v.h.run(0.2, 1e-4);
    EXPECT_REL_NEAR(v.h.last("V#P2#Flow"), qNom, 1e-9);
}

// With hysteresis width p_h the opening approached from below settles p_h/2 later.
TEST(HydraulicPressureReliefValve, HysteresisShiftsTheRisingCharacteristic) {
    const double p1 = 215e5, p2 = 1e5, pH = 8e5;
    Relief v(p1, p2, {{"p_h#Value", pH}});
    v.h.run(0.2, 1e-4);
    EXPECT_REL_NEAR(v.h.last("V#P2#Flow"), steadyFlow(p1, p2, 0.01, pH), 1e-6);
    EXPECT_LT(v.h.last("V#P2#Flow"), steadyFlow(p1, p2, 0.01));
}

// Between tanks (b2 = 0) the opening follows a first-order lag with time constant tao:
// x0 = xs (1 - e^(-t/tao)), the Tustin filter seeing the step half a step late.
TEST(HydraulicPressureReliefValve, OpeningFollowsFirstOrderLag) {
    const double p1 = 210e5, p2 = 1e5, tao = 0.004, dt = 1e-5;
    Relief v(p1, p2, {{"tao#Value", tao}});
    v.h.run(0.02, dt);
    const double xs = steadyFlow(p1, p2, 0.01) / std::sqrt(p1 - p2);
    const auto x = v.h.series("V#xv#Value");
    const auto& t = v.h.time();
    for (std::size_t k = 20; k < x.size(); k += 150) {
        const double s = t[k] - 0.5 * dt;
        EXPECT_REL_NEAR_FLOOR(x[k], xs * (1.0 - std::exp(-s / tao)), 1e-6, xs) << "t = " << t[k];
    }
}

// Outlet at -1 bar: its pressure would be negative, so it is held at 0 (c = Zc = 0), and from
// then on the valve sees p2 = 0: q = x0(p1, 0) sqrt(p1).
TEST(HydraulicPressureReliefValve, CavitatingOutletIsHeldAtZeroPressure) {
    const double p1 = 210e5;
    Relief v(p1, -1e5);
    v.h.run(0.2, 1e-4);
    const auto p2 = v.h.series("V#P2#Pressure"); // [0] is the tank's start value
    for (std::size_t k = 1; k < p2.size(); ++k) EXPECT_EQ(p2[k], 0.0);
    EXPECT_EQ(v.h.last("V#P2#Pressure"), 0.0);
    EXPECT_REL_NEAR(v.h.last("V#P2#Flow"), steadyFlow(p1, 0.0, 0.01), 1e-6);
}

TEST(HydraulicPressureReliefValve, RejectsBadParameters) {
    Relief a(1e5, 1e5, {{"tao#Value", 0.0}});
    EXPECT_THROW(a.h.run(0.01, 1e-4), koppla::Error);
    Relief b(1e5, 1e5, {{"k_cs", -1.0}});
    EXPECT_THROW(b.h.run(0.01, 1e-4), koppla::Error);
}

// initialize() resets the opening and the filter: a second run is identical.
TEST(HydraulicPressureReliefValve, SecondRunRepeatsTheFirst) {
    Relief v(215e5, 1e5, {{"p_h#Value", 8e5}});
    v.h.run(0.05, 1e-4);
    const auto first = v.h.series("V#xv#Value");
    v.h.run(0.05, 1e-4);
    EXPECT_EQ(v.h.series("V#xv#Value"), first);
}
