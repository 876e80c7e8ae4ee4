#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>
#include <string>

using koppla::testing::TlmHarness;

namespace {
void addMkc(TlmHarness& h, double F, std::initializer_list<std::pair<const char*, double>> load) {
    h.add("MechanicForceTransformer", "F1", {{"F#Value", F}});
    h.add("MechanicForceTransformer", "F2", {{"F#Value", 0.0}});
    h.add("MechanicMkcload1D", "L", load);
    h.connect("F1", "P1", "L", "Pm1");
    h.connect("L", "Pm2", "F2", "P1");
}

void addM2(TlmHarness& h, double F1, double F2, double F3,
           std::initializer_list<std::pair<const char*, double>> load) {
    h.add("MechanicForceTransformer", "F1", {{"F#Value", F1}});
    h.add("MechanicForceTransformer", "F2", {{"F#Value", F2}});
    h.add("MechanicForceTransformer", "F3", {{"F#Value", F3}});
    h.add("MechanicM2load1D", "L", load);
    h.connect("F1", "P1", "L", "Pm1");
    h.connect("F2", "P1", "L", "Pm2");
    h.connect("F3", "P1", "L", "Pm3");
}
} // namespace

// Without dry friction, critically damped (bL = 2 sqrt(kL mL), w = sqrt(kL/mL)) under a constant
// force: x2 = F/kL (1 - (1 + w t) e^(-w t)); the spring force output is kL x2.
TEST(MechanicMkcload1D, DampedSpringStepResponse) {
    const double F = 3.0, m = 1.0, k = 100.0, B = 20.0, w = 10.0;
    TlmHarness h;
    addMkc(h, F,
           {{"mL#Value", m},
            {"bL#Value", B},
            {"kL#Value", k},
            {"fc#Value", 0.0},
            {"xmin#Value", -1.0},
            {"xmax#Value", 1.0}});
    h.run(2.0, 1e-4);
    const auto& t = h.time();
    const auto x = h.series("L#Pm2#Position"), fs = h.series("L#fs#Value");
    const auto x1 = h.series("L#Pm1#Position");
    for (std::size_t i = 1000; i < t.size(); i += 1000) {
        EXPECT_REL_NEAR(x[i], F / k * (1.0 - (1.0 + w * t[i]) * std::exp(-w * t[i])), 1e-3)
            << "t = " << t[i];
        EXPECT_REL_NEAR(fs[i], k * x[i], 1e-15);
        EXPECT_EQ(x1[i], -x[i]);
    }
    EXPECT_REL_NEAR(h.last("L#Pm2#Position"), F / k, 1e-6);
}

// Below the dry friction force the load is held: the numerical friction bfc mL v / dt leaves a
// creep speed v = F dt / (bfc mL), against F t^2 / (2 mL) of a free load.
TEST(MechanicMkcload1D, DryFrictionHolds) {
    const double F = 5.0, m = 1000.0, dt = 1e-3, bfc = 1.0;
    TlmHarness h;
    addMkc(h, F,
           {{"mL#Value", m},
            {"fc#Value", 10.0},
            {"bfc#Value", bfc},
            {"kL#Value", 0.0},
            {"bL#Value", 0.0}});
    h.run(1.0, dt, 11);
    EXPECT_REL_NEAR(h.last("L#Pm2#Velocity"), F * dt / (bfc * m), 1e-2);
    EXPECT_LT(h.last("L#Pm2#Position"), 2.0 * F * dt * 1.0 / (bfc * m));
    EXPECT_GT(h.last("L#Pm2#Position"), 0.0);
}

// The stroke limit xmin = 0 holds a load pushed backwards.
TEST(MechanicMkcload1D, StrokeLimit) {
    TlmHarness h;
    addMkc(h, -50.0, {{"mL#Value", 1.0}, {"fc#Value", 0.0}});
    h.run(1.0, 1e-3, 11);
    EXPECT_EQ(h.last("L#Pm2#Position"), 0.0);
    EXPECT_NEAR(h.last("L#Pm2#Velocity"), 0.0, 1e-6);
}

// Without friction: momentum of the centre of gravity, (m1 + m2) vt' = f1 - f2, and of the
// relative motion, m1 m2 v3' = m2 f1 + m1 f2 - (m1 + m2) f3; the trapezoid integrates both
// constant slopes exactly; the two masses' velocities follow from vt and v3.
TEST(MechanicM2load1D, CentreOfGravityAndStroke) {
    const double m1 = 100.0, m2 = 200.0, F1 = 50.0, F2 = 10.0, F3 = 100.0, dt = 1e-3;
    const double M = m1 + m2, at = (F1 - F2) / M, a3 = (m2 * F1 + m1 * F2 - M * F3) / (m1 * m2);
    TlmHarness h;
    addM2(h, F1, F2, F3, {{"m1#Value", m1}, {"m2#Value", m2}, {"fc#Value", 0.0}});
    h.run(1.0, dt);
    const auto& t = h.time();
    const auto vt = h.series("L#vt#Value"), v3 = h.series("L#Pm3#Velocity");
    const auto v1 = h.series("L#Pm1#Velocity"), v2 = h.series("L#Pm2#Velocity");
    const auto x3 = h.series("L#Pm3#Position");
    for (std::size_t k = 2; k < t.size(); k += 61) {
        EXPECT_REL_NEAR(vt[k] - vt[k - 1], at * dt, 1e-9);
        EXPECT_REL_NEAR(v3[k] - v3[k - 1], a3 * dt, 1e-9);
        EXPECT_NEAR(vt[k], at * t[k], 1.5 * at * dt);
        EXPECT_NEAR(v1[k], -(vt[k] + m2 * v3[k] / M), 1e-12);
        EXPECT_NEAR(v2[k], vt[k] - m1 * v3[k] / M, 1e-12);
    }
    EXPECT_REL_NEAR(x3.back(), 0.5 * a3 * t.back() * t.back(), 5.0 * dt / t.back());
    EXPECT_EQ(h.last("L#Pm1#Force"), F1);
}

// The stroke stops at -xpmax and stays.
TEST(MechanicM2load1D, StrokeLimit) {
    TlmHarness h;
    addM2(h, 50.0, 10.0, 100.0, {{"m1#Value", 100.0}, {"m2#Value", 200.0}, {"fc#Value", 0.0}});
    h.run(3.0, 1e-3, 11);
    EXPECT_NEAR(h.last("L#Pm3#Position"), -1.0, 1e-9);
    EXPECT_NEAR(h.last("L#Pm3#Velocity"), 0.0, 1e-6);
}

namespace {
void addM3(TlmHarness& h, const double (&F)[3],
           std::initializer_list<std::pair<const char*, double>> load) {
    h.add("MechanicM3load1D", "L", load);
    for (int i = 0; i < 3; ++i) {
        const std::string n = "F" + std::to_string(i + 1);
        h.add("MechanicForceTransformer", n, {{"F#Value", F[i]}});
        h.connect(n, "P1", "L", "Pm" + std::to_string(i + 1));
    }
}
} // namespace

// Without ground friction and without dry friction the internal forces (the viscous couplings
// b12, b13) cancel in the sum: the total momentum changes by -(F1 + F2 + F3) dt every step,
// (to the Newton solution's rounding), while the relative motions are damped.
TEST(MechanicM3load1D, TotalMomentum) {
    const double F[3] = {30.0, -5.0, 10.0}, m[3] = {10.0, 1.0, 2.0}, dt = 1e-3;
    TlmHarness h;
    addM3(h, F,
          {{"m1Mass#Value", m[0]},
           {"m2Mass#Value", m[1]},
           {"m3Mass#Value", m[2]},
           {"m1FrictionViscousCoeff#Value", 0.0},
           {"m2FrictionViscousCoeff#Value", 0.0},
           {"m3FrictionViscousCoeff#Value", 0.0},
           {"m1FrictionCoulomb#Value", 0.0},
           {"m2FrictionCoulomb#Value", 0.0},
           {"m3FrictionCoulomb#Value", 0.0},
           {"m12FrictionCoulomb#Value", 0.0},
           {"m13FrictionCoulomb#Value", 0.0}});
    h.run(3.0, dt); // 30 time constants of the couplings
    const auto v1 = h.series("L#Pm1#Velocity"), v2 = h.series("L#Pm2#Velocity");
    const auto v3 = h.series("L#Pm3#Velocity");
    const double sumF = F[0] + F[1] + F[2];
    for (std::size_t k = 2; k < v1.size(); k += 43) {
        const double p = m[0] * v1[k] + m[1] * v2[k] + m[2] * v3[k];
        const double p0 = m[0] * v1[k - 1] + m[1] * v2[k - 1] + m[2] * v3[k - 1];
        EXPECT_NEAR(p - p0, -sumF * dt, 1e-6 * sumF * dt);
    }
    // The couplings damp the relative motion: in the end all move with the common acceleration.
    const std::size_t n = v1.size() - 1;
    EXPECT_REL_NEAR(v1[n] - v1[n - 1], -sumF / (m[0] + m[1] + m[2]) * dt, 1e-6);
    EXPECT_REL_NEAR(v2[n] - v2[n - 1], -sumF / (m[0] + m[1] + m[2]) * dt, 1e-6);
}

// Uncoupled (b12 = b13 = 0, no dry friction), each mass reaches its terminal velocity
// v_i = -F_i / b_i (m_i v_i' = -f_i - b_i v_i); the outputs report -direction v_i and
// offset - direction x_i.
TEST(MechanicM3load1D, TerminalVelocitiesAndOutputs) {
    const double F[3] = {30.0, -5.0, 10.0}, b[3] = {10.0, 2.0, 4.0};
    TlmHarness h;
    addM3(h, F,
          {{"m1Mass#Value", 1.0},
           {"m2Mass#Value", 1.0},
           {"m3Mass#Value", 1.0},
           {"m1FrictionViscousCoeff#Value", b[0]},
           {"m2FrictionViscousCoeff#Value", b[1]},
           {"m3FrictionViscousCoeff#Value", b[2]},
           {"m12FrictionViscousCoeff#Value", 0.0},
           {"m13FrictionViscousCoeff#Value", 0.0},
           {"m1FrictionCoulomb#Value", 0.0},
           {"m2FrictionCoulomb#Value", 0.0},
           {"m3FrictionCoulomb#Value", 0.0},
           {"m12FrictionCoulomb#Value", 0.0},
           {"m13FrictionCoulomb#Value", 0.0},
           {"m2Direction#Value", -1.0},
           {"m2PositionOffset#Value", 0.5}});
    h.run(10.0, 1e-3, 11);
    for (int i = 0; i < 3; ++i)
        EXPECT_REL_NEAR(h.last("L#Pm" + std::to_string(i + 1) + "#Velocity"), -F[i] / b[i], 1e-6);
    EXPECT_EQ(h.last("L#m2Velocity#Value"), h.last("L#Pm2#Velocity"));
    EXPECT_EQ(h.last("L#m2Position#Value"), 0.5 + h.last("L#Pm2#Position"));
    EXPECT_REL_NEAR(h.last("L#m1FrictionForce#Value"), b[0] * h.last("L#Pm1#Velocity"), 1e-12);
}
