#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>

using koppla::testing::TlmHarness;

namespace {

// A mass with Coulomb friction between two force sources (both Zc = 0): F1 pushes on P1 from
// t = kOn (a step, so that the start forces are zero: Hopsan starts the integrator's delayed
// input at f1 - f2 in newtons, a kick that the closed forms below leave out).
constexpr double kOn = 0.01;
void addFrictionMass(TlmHarness& h, double F1,
                     std::initializer_list<std::pair<const char*, double>> mass) {
    h.add("SignalStep", "On", {{"y_0#Value", 0.0}, {"y_A#Value", F1}, {"t_step#Value", kOn}});
    h.add("MechanicForceTransformer", "F1");
    h.connect("On", "out", "F1", "F");
    h.add("MechanicForceTransformer", "F2", {{"F#Value", 0.0}});
    h.add("MechanicTranslationalMassWithCoulombFriction", "M", mass);
    h.connect("F1", "P1", "M", "P1");
    h.connect("M", "P2", "F2", "P1");
}

} // namespace

// Below the static friction force the mass never moves (f_k < F < f_s); at F = f_s it slides.
TEST(MechanicTranslationalMassWithCoulombFriction, SticksBelowStaticFriction) {
    for (const double F : {49.9, -49.9, 46.0}) {
        TlmHarness h;
        addFrictionMass(h, F,
                        {{"m", 1.0}, {"b#Value", 0.0}, {"f_s#Value", 50.0}, {"f_k#Value", 45.0}});
        h.run(1.0, 1e-3);
        for (const double x : h.series("M#P2#Position")) EXPECT_EQ(x, 0.0);
        for (const double v : h.series("M#P2#Velocity")) EXPECT_EQ(v, 0.0);
        // A sticking mass passes the force through: f1 = c1 = F.
        EXPECT_EQ(h.last("M#P1#Force"), F);
    }
    TlmHarness h;
    addFrictionMass(h, 50.0,
                    {{"m", 1.0}, {"b#Value", 0.0}, {"f_s#Value", 50.0}, {"f_k#Value", 45.0}});
    h.run(0.1, 1e-3);
    EXPECT_GT(h.last("M#P2#Velocity"), 0.0);
}

// Above f_s the mass slides with the constant acceleration a = (F - f_k)/m (both directions):
// the trapezoid rule integrates it exactly, v[k] - v[k-1] = a dt, after the step on which it
// breaks loose (Hopsan starts moving one step late). x follows a t^2/2 within a few dt.
TEST(MechanicTranslationalMassWithCoulombFriction, SlidesWithKineticFriction) {
    for (const double sign : {1.0, -1.0}) {
        const double F = sign * 80.0, m = 4.0, fk = 45.0, dt = 1e-3;
        const double a = (F - sign * fk) / m;
        TlmHarness h;
        addFrictionMass(h, F, {{"m", m}, {"b#Value", 0.0}, {"f_s#Value", 50.0}, {"f_k#Value", fk}});
        h.run(1.0, dt);
        const auto& t = h.time();
        const auto v = h.series("M#P2#Velocity"), x = h.series("M#P2#Position");
        for (std::size_t k = std::size_t(kOn / dt) + 3; k < t.size(); k += 37) {
            EXPECT_REL_NEAR(v[k] - v[k - 1], a * dt, 1e-9);
            EXPECT_NEAR(v[k], a * (t[k] - kOn), 3.0 * dt * std::fabs(F) / m);
        }
        const double ts = t.back() - kOn;
        EXPECT_REL_NEAR(x.back(), 0.5 * a * ts * ts, 5.0 * dt / ts);
        EXPECT_EQ(h.last("M#P1#Velocity"), -h.last("M#P2#Velocity"));
    }
}

// With viscous friction the sliding mass reaches the terminal velocity (F - f_k)/b.
TEST(MechanicTranslationalMassWithCoulombFriction, TerminalVelocity) {
    const double F = 100.0, fk = 45.0, b = 10.0;
    TlmHarness h;
    addFrictionMass(h, F, {{"m", 1.0}, {"b#Value", b}, {"f_s#Value", 50.0}, {"f_k#Value", fk}});
    h.run(3.0, 1e-4, 11);
    EXPECT_REL_NEAR(h.last("M#P2#Velocity"), (F - fk) / b, 1e-9);
}

// Pushed, then released at t_off: the kinetic friction stops the mass after v_off m / f_k, over
// the distance v_off^2 m / (2 f_k); then it sticks (0 < f_s) with v = 0 exactly.
TEST(MechanicTranslationalMassWithCoulombFriction, StopsAndSticksAfterRelease) {
    const double F = 100.0, m = 2.0, fk = 40.0, tOff = 0.5, dt = 1e-4;
    TlmHarness h;
    h.add("SignalStep", "Push", {{"y_0#Value", F}, {"y_A#Value", -F}, {"t_step#Value", tOff}});
    h.add("MechanicForceTransformer", "F1");
    h.add("MechanicForceTransformer", "F2", {{"F#Value", 0.0}});
    h.add("MechanicTranslationalMassWithCoulombFriction", "M",
          {{"m", m}, {"b#Value", 0.0}, {"f_s#Value", 50.0}, {"f_k#Value", fk}});
    h.connect("Push", "out", "F1", "F");
    h.connect("F1", "P1", "M", "P1");
    h.connect("M", "P2", "F2", "P1");
    h.run(2.0, dt);
    const auto& t = h.time();
    const auto v = h.series("M#P2#Velocity"), x = h.series("M#P2#Position");
    const std::size_t kOff = std::size_t(tOff / dt + 0.5) + 2; // surely released
    const double vOff = v[kOff], xOff = x[kOff];
    EXPECT_REL_NEAR(vOff, (F - fk) / m * tOff, 5.0 * dt / tOff);
    const double tStop = t[kOff] + vOff * m / fk;
    for (std::size_t k = 0; k < t.size(); ++k)
        if (t[k] > tStop + 2.0 * dt) {
            EXPECT_EQ(v[k], 0.0);
            EXPECT_EQ(x[k], x.back());
        }
    EXPECT_REL_NEAR(x.back(), xOff + vOff * vOff * m / (2.0 * fk), 1e-3);
}

// The end stop x_max holds the sliding mass: x = x_max, v = 0 from then on.
TEST(MechanicTranslationalMassWithCoulombFriction, StopsAtXMax) {
    const double limit = 0.01;
    TlmHarness h;
    addFrictionMass(h, 80.0,
                    {{"m", 1.0},
                     {"b#Value", 0.0},
                     {"f_s#Value", 50.0},
                     {"f_k#Value", 45.0},
                     {"x_max#Value", limit}});
    h.run(0.5, 1e-4);
    const double tHit = kOn + std::sqrt(2.0 * limit / 35.0);
    const auto& t = h.time();
    const auto x = h.series("M#P2#Position"), v = h.series("M#P2#Velocity");
    for (std::size_t k = 0; k < t.size(); ++k) {
        if (t[k] > tHit + 1e-3) {
            EXPECT_EQ(x[k], limit);
            EXPECT_EQ(v[k], 0.0);
        }
        EXPECT_LE(x[k], limit);
    }
}

// The multiport version: two sources of F/2 on P1 act like one of F, and the two connections of
// P2 keep their start offset (0 and 0.3 m).
TEST(MechanicTranslationalMassWithCoulombFrictionAndMultiPorts, SlidesAsOneMass) {
    const double F = 80.0, m = 4.0, fk = 45.0, dt = 1e-3, a = (F - fk) / m;
    TlmHarness h;
    h.add("MechanicForceTransformer", "F1a", {{"F#Value", F / 2.0}});
    h.add("MechanicForceTransformer", "F1b", {{"F#Value", F / 2.0}});
    h.add("MechanicForceTransformer", "F2a", {{"F#Value", 0.0}});
    h.add("MechanicForceTransformer", "F2b", {{"F#Value", 0.0}, {"P1#Position", 0.3}});
    h.add("MechanicTranslationalMassWithCoulombFrictionAndMultiPorts", "M",
          {{"m", m}, {"b#Value", 0.0}, {"f_s#Value", 50.0}, {"f_k#Value", fk}});
    h.connect("F1a", "P1", "M", "P1");
    h.connect("F1b", "P1", "M", "P1");
    h.connect("M", "P2", "F2a", "P1");
    h.connect("M", "P2", "F2b", "P1");
    h.run(1.0, dt);
    const auto& t = h.time();
    const auto v = h.series("F2a#P1#Velocity"), x = h.series("F2a#P1#Position");
    const auto xb = h.series("F2b#P1#Position"), v1 = h.series("F1a#P1#Velocity");
    for (std::size_t k = 3; k < t.size(); k += 37) {
        EXPECT_REL_NEAR(v[k] - v[k - 1], a * dt, 1e-9);
        EXPECT_NEAR(v[k], a * t[k], 3.0 * dt * F / m);
        EXPECT_REL_NEAR(xb[k], 0.3 + x[k], 1e-12);
        EXPECT_EQ(v1[k], -v[k]);
    }
    EXPECT_EQ(h.last("F1b#P1#EquivalentMass"), m);
}

// Two connections on P1 below the static friction: no motion.
TEST(MechanicTranslationalMassWithCoulombFrictionAndMultiPorts, SticksBelowStaticFriction) {
    TlmHarness h;
    h.add("MechanicForceTransformer", "F1a", {{"F#Value", 30.0}});
    h.add("MechanicForceTransformer", "F1b", {{"F#Value", 19.0}});
    h.add("MechanicForceTransformer", "F2", {{"F#Value", 0.0}});
    h.add("MechanicTranslationalMassWithCoulombFrictionAndMultiPorts", "M",
          {{"f_s#Value", 50.0}, {"f_k#Value", 45.0}});
    h.connect("F1a", "P1", "M", "P1");
    h.connect("F1b", "P1", "M", "P1");
    h.connect("M", "P2", "F2", "P1");
    h.run(0.5, 1e-3);
    for (const double x : h.series("F2#P1#Position")) EXPECT_EQ(x, 0.0);
}

// The rotational inertia with Coulomb friction: held below t_s, above it the angular
// acceleration (T - t_k)/J is integrated exactly (after the breakaway step).
TEST(MechanicRotationalInertiaWithCoulombFriction, SticksThenSlides) {
    for (const double T : {49.0, 80.0}) {
        const double J = 2.0, tk = 45.0, dt = 1e-3;
        TlmHarness h;
        h.add("MechanicTorqueTransformer", "Drive", {{"T#Value", T}});
        h.add("MechanicRotationalInertiaWithCoulombFriction", "I",
              {{"J#Value", J}, {"B#Value", 0.0}, {"t_s", 50.0}, {"t_k", tk}});
        h.add("MechanicTorqueTransformer", "Free", {{"T#Value", 0.0}});
        h.connect("Drive", "P1", "I", "P1");
        h.connect("I", "P2", "Free", "P1");
        h.run(1.0, dt);
        const auto w = h.series("I#P2#AngularVelocity");
        if (T < 50.0) {
            for (const double wk : w) EXPECT_EQ(wk, 0.0);
            continue;
        }
        for (std::size_t k = 3; k < w.size(); k += 41)
            EXPECT_REL_NEAR(w[k] - w[k - 1], (T - tk) / J * dt, 1e-9);
        EXPECT_EQ(h.last("I#P1#Angle"), -h.last("I#P2#Angle"));
    }
}
