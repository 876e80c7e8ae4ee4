#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

using koppla::testing::TlmHarness;

// Momentum: with constant forces and no damping m v = (sum F1 - sum F2) t. The trapezoid starts
// from u[-1] = 0 (as in Hopsan), so exactly v[k] = a (t[k] - dt/2).
TEST(MechanicMultiPortTranslationalMass, MomentumFromConstantForces) {
    const double m = 2.0, dt = 1e-3, a = (3.0 + 5.0 - 2.0) / m;
    TlmHarness h;
    h.add("MechanicForceTransformer", "F1a", {{"F#Value", 3.0}});
    h.add("MechanicForceTransformer", "F1b", {{"F#Value", 5.0}, {"P1#Position", -0.2}});
    h.add("MechanicForceTransformer", "F2", {{"F#Value", 2.0}});
    h.add("MechanicMultiPortTranslationalMass", "M", {{"m#Value", m}, {"B#Value", 0.0}});
    h.connect("F1a", "P1", "M", "P1");
    h.connect("F1b", "P1", "M", "P1");
    h.connect("M", "P2", "F2", "P1");
    h.run(1.0, dt);
    const auto& t = h.time();
    const auto v = h.series("F2#P1#Velocity"), x = h.series("F2#P1#Position");
    const auto x1a = h.series("F1a#P1#Position"), x1b = h.series("F1b#P1#Position");
    for (std::size_t k = 1; k < t.size(); k += 53) {
        EXPECT_REL_NEAR(v[k], a * (t[k] - dt / 2.0), 1e-9);
        EXPECT_REL_NEAR(x[k], 0.5 * a * t[k] * t[k], 2.0 * dt / t[k]);
        EXPECT_NEAR(x1a[k], -x[k], 1e-12);
        EXPECT_NEAR(x1b[k], -0.2 - x[k], 1e-12);
    }
    EXPECT_EQ(h.last("F1b#P1#EquivalentMass"), m);
}

// With damping B: v = (F/B)(1 - exp(-B t/m)); the end stop x_min holds it afterwards.
TEST(MechanicMultiPortTranslationalMass, DampedVelocityAndStop) {
    const double F = 4.0, m = 1.0, B = 8.0;
    TlmHarness h;
    h.add("MechanicForceTransformer", "F1", {{"F#Value", F}});
    h.add("MechanicForceTransformer", "F2", {{"F#Value", 0.0}});
    h.add("MechanicMultiPortTranslationalMass", "M", {{"m#Value", m}, {"B#Value", B}});
    h.connect("F1", "P1", "M", "P1");
    h.connect("M", "P2", "F2", "P1");
    h.run(1.0, 1e-4);
    const auto& t = h.time();
    const auto v = h.series("F2#P1#Velocity");
    for (std::size_t k = 500; k < t.size(); k += 500)
        EXPECT_REL_NEAR(v[k], F / B * (1.0 - std::exp(-B * t[k] / m)), 1e-3);

    TlmHarness s;
    s.add("MechanicForceTransformer", "F1", {{"F#Value", -F}});
    s.add("MechanicForceTransformer", "F2", {{"F#Value", 0.0}});
    s.add("MechanicMultiPortTranslationalMass", "M",
          {{"m#Value", m}, {"B#Value", 0.0}, {"x_min#Value", -0.01}});
    s.connect("F1", "P1", "M", "P1");
    s.connect("M", "P2", "F2", "P1");
    s.run(0.5, 1e-4);
    EXPECT_EQ(s.last("F2#P1#Position"), -0.01);
    EXPECT_EQ(s.last("F2#P1#Velocity"), 0.0);
}

// A mass on two TLM springs in series through the lossless connector: the connector is massless,
// so f1 = f2 every step, and the mass oscillates with the period of the series stiffness
// k1 k2 / (k1 + k2) about the static deflection F / k.
TEST(MechanicTranslationalLosslessConnector, TransmitsForceBetweenSprings) {
    const double F = 10.0, m = 1.0, k1 = 2e4, k2 = 3e4, dt = 1e-5;
    const double k = k1 * k2 / (k1 + k2), period = 2.0 * std::numbers::pi * std::sqrt(m / k);
    TlmHarness h;
    h.add("MechanicForceTransformer", "F", {{"F#Value", F}});
    h.add("MechanicTranslationalMass", "M", {{"m", m}, {"B#Value", 0.0}});
    h.add("MechanicTranslationalSpring", "S1", {{"k#Value", k1}});
    h.add("MechanicTranslationalLosslessConnector", "L");
    h.add("MechanicTranslationalSpring", "S2", {{"k#Value", k2}});
    h.add("MechanicFixedPosition", "Wall");
    h.connect("F", "P1", "M", "P1");
    h.connect("M", "P2", "S1", "P1");
    h.connect("S1", "P2", "L", "P1");
    h.connect("L", "P2", "S2", "P1");
    h.connect("S2", "P2", "Wall", "Pm1");
    h.run(4.2 * period, dt);
    const auto& t = h.time();
    const auto f1 = h.series("L#P1#Force"), f2 = h.series("L#P2#Force");
    for (std::size_t i = 0; i < t.size(); i += 101) EXPECT_NEAR(f1[i], f2[i], 1e-9 * F);
    const auto x = h.series("M#P2#Position");
    std::vector<double> crossings;
    for (std::size_t i = 1; i < x.size(); ++i) {
        const double a = x[i - 1] - F / k, b = x[i] - F / k;
        if (a < 0.0 && b >= 0.0) crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * a / (a - b));
    }
    ASSERT_EQ(crossings.size(), 4u);
    EXPECT_REL_NEAR((crossings.back() - crossings.front()) / 3.0, period, 5e-3);
    EXPECT_REL_NEAR(*std::max_element(x.begin(), x.end()), 2.0 * F / k, 2e-2);
}

// The lever's force ratio: P2 moves w = (L1 + L2)/L1 times as far as P1, so a force F on P1
// balances F / w on P2 and nothing moves.
TEST(MechanicTranslationalMassWithLever, ForceRatioBalances) {
    const double L1 = 0.4, L2 = 1.2, w = (L1 + L2) / L1, F = 100.0;
    TlmHarness h;
    // Both forces step on after the start: Hopsan starts the lever's delayed input at
    // (f1 - f2)/m without the lever ratio, a kick that balanced start forces would get.
    h.add("SignalStep", "On1", {{"y_0#Value", 0.0}, {"y_A#Value", F}, {"t_step#Value", 0.01}});
    h.add("SignalStep", "On2", {{"y_0#Value", 0.0}, {"y_A#Value", F / w}, {"t_step#Value", 0.01}});
    h.add("MechanicForceTransformer", "F1");
    h.add("MechanicForceTransformer", "F2");
    h.add("MechanicTranslationalMassWithLever", "M", {{"L_1", L1}, {"L_2", L2}, {"m#Value", 5.0}});
    h.connect("On1", "out", "F1", "F");
    h.connect("On2", "out", "F2", "F");
    h.connect("F1", "P1", "M", "P1");
    h.connect("M", "P2", "F2", "P1");
    h.run(1.0, 1e-3);
    EXPECT_NEAR(h.last("M#P2#Velocity"), 0.0, 1e-12);
    EXPECT_NEAR(h.last("M#P2#Position"), 0.0, 1e-12);
    EXPECT_REL_NEAR(h.last("M#P1#Force"), F, 1e-15);
    EXPECT_REL_NEAR(h.last("M#P1#EquivalentMass"), 5.0 * w, 1e-15);
}

// Unbalanced, the mass reaches the terminal velocity v2 = (F1 / w - F2) / B, P1 moves 1/w as
// fast the other way; power in at P1 = power out at P2 + the damper's B v2^2.
TEST(MechanicTranslationalMassWithLever, TerminalVelocityAndPower) {
    const double L1 = 0.5, L2 = 1.0, w = 3.0, F1 = 90.0, F2 = 10.0, B = 4.0;
    TlmHarness h;
    h.add("MechanicForceTransformer", "F1", {{"F#Value", F1}, {"P1#Position", 0.1}});
    h.add("MechanicForceTransformer", "F2", {{"F#Value", F2}});
    h.add("MechanicTranslationalMassWithLever", "M",
          {{"L_1", L1}, {"L_2", L2}, {"m#Value", 1.0}, {"B#Value", B}});
    h.connect("F1", "P1", "M", "P1");
    h.connect("M", "P2", "F2", "P1");
    h.run(5.0, 1e-4, 11);
    const double v2 = (F1 / w - F2) / B;
    EXPECT_REL_NEAR(h.last("M#P2#Velocity"), v2, 1e-6);
    EXPECT_REL_NEAR(h.last("M#P1#Velocity"), -v2 / w, 1e-6);
    EXPECT_REL_NEAR(h.last("M#P1#Position"), -h.last("M#P2#Position") / w, 1e-12);
    const double pIn = -h.last("M#P1#Force") * h.last("M#P1#Velocity");
    const double pOut = h.last("M#P2#Force") * h.last("M#P2#Velocity");
    EXPECT_REL_NEAR(pIn, pOut + B * v2 * v2, 1e-6);
}

// A movable pulley: the rope force F on P1 acts twice on the pulley, so F balances 2F on P2;
// unbalanced it reaches v2 = (2 F1 - F2)/B with the rope end moving twice as fast.
TEST(MechanicPulley, ForceAndVelocityRatio) {
    {
        TlmHarness h;
        h.add("MechanicForceTransformer", "F1", {{"F#Value", 30.0}});
        h.add("MechanicForceTransformer", "F2", {{"F#Value", 60.0}});
        h.add("MechanicPulley", "P", {{"m", 2.0}});
        h.connect("F1", "P1", "P", "P1");
        h.connect("P", "P2", "F2", "P1");
        h.run(1.0, 1e-3);
        EXPECT_NEAR(h.last("P#P2#Velocity"), 0.0, 1e-12);
        EXPECT_NEAR(h.last("P#P1#Position"), 0.0, 1e-12);
    }
    const double F1 = 30.0, F2 = 20.0, B = 5.0, v2 = (2.0 * F1 - F2) / B;
    TlmHarness h;
    h.add("MechanicForceTransformer", "F1", {{"F#Value", F1}});
    h.add("MechanicForceTransformer", "F2", {{"F#Value", F2}});
    h.add("MechanicPulley", "P", {{"m", 1.0}, {"B#Value", B}});
    h.connect("F1", "P1", "P", "P1");
    h.connect("P", "P2", "F2", "P1");
    h.run(5.0, 1e-4, 11);
    EXPECT_REL_NEAR(h.last("P#P2#Velocity"), v2, 1e-6);
    EXPECT_REL_NEAR(h.last("P#P1#Velocity"), -2.0 * v2, 1e-6);
    EXPECT_REL_NEAR(h.last("P#P1#Position"), -2.0 * h.last("P#P2#Position"), 1e-12);
}
