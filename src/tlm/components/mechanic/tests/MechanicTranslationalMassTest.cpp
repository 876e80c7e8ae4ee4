#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

using koppla::testing::TlmHarness;

namespace {

// A mass between two force sources: F1 pushes on P1, F2 on P2 (both with Zc = 0).
void addMassBetweenForces(TlmHarness& h, double F1, double F2,
                          std::initializer_list<std::pair<const char*, double>> mass) {
    h.add("MechanicForceTransformer", "F1", {{"F#Value", F1}, {"P1#Position", 0.5}});
    h.add("MechanicForceTransformer", "F2", {{"F#Value", F2}});
    h.add("MechanicTranslationalMass", "M", mass);
    h.connect("F1", "P1", "M", "P1");
    h.connect("M", "P2", "F2", "P1");
}

} // namespace

// m x'' = F from rest: v = F t / m and x = F t^2 / (2m). The velocity filter integrates a
// constant exactly (trapezoid). The Tustin double integrator started with u[-1] = u[-2] = F and
// x[0] = x[-1] = 0 gives x_k = F T^2 k (k + 1) / (2m) (solve x_k - 2x_{k-1} + x_{k-2} = F T^2/m),
// i.e. the closed form with a relative error T/t.
TEST(MechanicTranslationalMass, ConstantForceAccelerates) {
    const double F = 2.0, m = 4.0, T = 1e-3;
    TlmHarness h;
    addMassBetweenForces(h, F, 0.0, {{"m", m}, {"B#Value", 0.0}});
    h.run(1.0, T);
    const auto& t = h.time();
    const auto x2 = h.series("M#P2#Position"), v2 = h.series("M#P2#Velocity");
    const auto x1 = h.series("M#P1#Position"), v1 = h.series("M#P1#Velocity");
    for (std::size_t k = 1; k < t.size(); k += 97) {
        const double kd = double(k);
        EXPECT_REL_NEAR(v2[k], F * t[k] / m, 1e-9);
        EXPECT_REL_NEAR(x2[k], F * T * T * kd * (kd + 1.0) / (2.0 * m), 1e-9);
        EXPECT_REL_NEAR(x2[k], F * t[k] * t[k] / (2.0 * m), 1.01 * T / t[k]);
        // P1 moves the other way; its position is measured from the start length x1 + x2 = 0.5.
        EXPECT_REL_NEAR(v1[k], -v2[k], 1e-15);
        EXPECT_REL_NEAR(x1[k], 0.5 - x2[k], 1e-12);
    }
    EXPECT_REL_NEAR(h.last("M#P1#Force"), F, 1e-15); // f1 = c1 + Zc1 v1, Zc1 = 0
    EXPECT_REL_NEAR(h.last("M#P1#EquivalentMass"), m, 1e-15);
    EXPECT_REL_NEAR(h.last("M#P2#EquivalentMass"), m, 1e-15);
}

// Critically damped mass on its own spring k (B = 2 sqrt(k m), w = sqrt(k/m)) under a constant
// force: x(t) = F/k (1 - (1 + w t) e^(-w t)).
TEST(MechanicTranslationalMass, DampedSpringStepResponse) {
    const double F = 3.0, m = 1.0, k = 100.0, B = 20.0, w = 10.0;
    TlmHarness h;
    addMassBetweenForces(h, F, 0.0, {{"m", m}, {"B#Value", B}, {"k#Value", k}});
    h.run(2.0, 1e-4);
    const auto& t = h.time();
    const auto x2 = h.series("M#P2#Position");
    for (std::size_t i = 1000; i < t.size(); i += 1000) {
        const double exact = F / k * (1.0 - (1.0 + w * t[i]) * std::exp(-w * t[i]));
        EXPECT_REL_NEAR(x2[i], exact, 1e-3) << "t = " << t[i];
    }
    EXPECT_REL_NEAR(h.last("M#P2#Position"), F / k, 1e-6);
}

// A mass on a TLM spring to a fixed point, pulled by a constant force from rest: it oscillates
// between 0 and 2F/k around F/k with the period 2 pi sqrt(m/k). The TLM spring and the Tustin mass
// are accurate to order w dt (here 1e-3): the period comes out about w dt / 2 short and the
// amplitude grows by about (pi/2) w dt per period (Hopsan gives the same numbers), so the bounds
// below are w dt for the period and 2 w dt for the first peak.
TEST(MechanicTranslationalMass, MassSpringOscillatorPeriod) {
    const double F = 50.0, m = 1.0, k = 1e4, dt = 1e-5;
    const double w = std::sqrt(k / m), period = 2.0 * std::numbers::pi / w;
    TlmHarness h;
    h.add("MechanicForceTransformer", "F1", {{"F#Value", F}});
    h.add("MechanicTranslationalMass", "M", {{"m", m}, {"B#Value", 0.0}});
    h.add("MechanicTranslationalSpring", "S", {{"k#Value", k}});
    h.add("MechanicFixedPosition", "Wall");
    h.connect("F1", "P1", "M", "P1");
    h.connect("M", "P2", "S", "P1");
    h.connect("S", "P2", "Wall", "Pm1");
    h.run(5.2 * period, dt);
    const auto& t = h.time();
    const auto x = h.series("M#P2#Position");
    // Upward crossings of the equilibrium F/k, linearly interpolated.
    std::vector<double> crossings;
    for (std::size_t i = 1; i < x.size(); ++i) {
        const double a = x[i - 1] - F / k, b = x[i] - F / k;
        if (a < 0.0 && b >= 0.0) crossings.push_back(t[i - 1] + (t[i] - t[i - 1]) * a / (a - b));
    }
    ASSERT_EQ(crossings.size(), 5u);
    EXPECT_REL_NEAR((crossings.back() - crossings.front()) / 4.0, period, w * dt);
    // First period: the peak is 2F/k; the wall carries the spring force k x, peak 2F.
    const std::size_t firstPeriod = std::size_t(period / dt);
    const auto fWall = h.series("Wall#Pm1#Force");
    EXPECT_REL_NEAR(*std::max_element(x.begin(), x.begin() + long(firstPeriod)), 2.0 * F / k,
                    2.0 * w * dt);
    EXPECT_REL_NEAR(*std::max_element(fWall.begin(), fWall.begin() + long(firstPeriod)), 2.0 * F,
                    2.0 * w * dt);
    EXPECT_NEAR(*std::min_element(x.begin(), x.end()), 0.0, 1e-3 * F / k);
}

// End stops: pushed towards x_max, the mass follows x_k = F T^2 k (k + 1) / (2m) (see above) until
// it reaches x_max near t = sqrt(2 m x_max / F) and then rests there (perfectly inelastic);
// likewise towards x_min.
TEST(MechanicTranslationalMass, StopsAtXMaxAndXMin) {
    for (const double sign : {1.0, -1.0}) {
        const double F = sign * 1.0, m = 1.0, limit = 0.02, T = 1e-4;
        TlmHarness h;
        addMassBetweenForces(
            h, F, 0.0,
            {{"m", m}, {"B#Value", 0.0}, {"x_min#Value", -limit}, {"x_max#Value", limit}});
        h.run(0.5, T);
        const double tHit = std::sqrt(2.0 * m * limit / std::fabs(F)); // 0.2 s
        const auto& t = h.time();
        const auto x = h.series("M#P2#Position"), v = h.series("M#P2#Velocity");
        for (std::size_t i = 100; i < t.size(); i += 100) {
            if (t[i] < tHit - 1e-3) {
                const double kd = double(i);
                EXPECT_REL_NEAR(x[i], F * T * T * kd * (kd + 1.0) / (2.0 * m), 1e-9);
                EXPECT_REL_NEAR(v[i], F * t[i] / m, 1e-9);
            } else if (t[i] > tHit + 1e-3) {
                EXPECT_EQ(x[i], sign * limit);
                EXPECT_EQ(v[i], 0.0);
            }
        }
    }
}

// With matching start velocities (v1 = -v2) and no force the mass coasts: x2 = v0 t.
TEST(MechanicTranslationalMass, CoastsWithStartVelocity) {
    TlmHarness h;
    h.add("MechanicForceTransformer", "F1", {{"P1#Velocity", -1.5}});
    h.add("MechanicForceTransformer", "F2", {{"P1#Velocity", 1.5}});
    h.add("MechanicTranslationalMass", "M", {{"m", 2.0}, {"B#Value", 0.0}});
    h.connect("F1", "P1", "M", "P1");
    h.connect("M", "P2", "F2", "P1");
    h.run(1.0, 1e-3);
    EXPECT_REL_NEAR(h.last("M#P2#Velocity"), 1.5, 1e-12);
    EXPECT_REL_NEAR(h.last("M#P2#Position"), 1.5, 1e-9);
}

// initialize() resets all state: a second run of the same components repeats the first exactly
// (mass, spring and fixed point, with the x_max stop reached).
TEST(MechanicTranslationalMass, SecondRunRepeatsTheFirst) {
    TlmHarness h;
    h.add("MechanicForceTransformer", "F1", {{"F#Value", 50.0}, {"P1#Position", 1.0}});
    h.add("MechanicTranslationalMass", "M", {{"m", 1.0}, {"B#Value", 1.0}, {"x_max#Value", 8e-3}});
    h.add("MechanicTranslationalSpring", "S", {{"k#Value", 1e4}});
    h.add("MechanicFixedPosition", "Wall");
    h.connect("F1", "P1", "M", "P1");
    h.connect("M", "P2", "S", "P1");
    h.connect("S", "P2", "Wall", "Pm1");
    h.run(0.2, 1e-5);
    const auto x = h.series("M#P1#Position"), f = h.series("Wall#Pm1#Force");
    h.run(0.2, 1e-5);
    EXPECT_EQ(h.series("M#P1#Position"), x);
    EXPECT_EQ(h.series("Wall#Pm1#Force"), f);
}

TEST(MechanicTranslationalMass, MismatchedStartVelocitiesAreAnError) {
    TlmHarness h;
    h.add("MechanicForceTransformer", "F1", {{"P1#Velocity", 1.0}});
    h.add("MechanicForceTransformer", "F2", {{"P1#Velocity", 1.0}});
    h.add("MechanicTranslationalMass", "M");
    h.connect("F1", "P1", "M", "P1");
    h.connect("M", "P2", "F2", "P1");
    EXPECT_THROW(h.run(0.01, 1e-3), koppla::Error);
}

TEST(MechanicTranslationalMass, NonPositiveMassIsAnError) {
    TlmHarness h;
    addMassBetweenForces(h, 1.0, 0.0, {{"m", 0.0}});
    EXPECT_THROW(h.run(0.01, 1e-3), koppla::Error);
}
