#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>

using koppla::testing::TlmHarness;

// The single gear reverses the direction: w1 = omega w2; with a torque T on P1 and a free P2,
// J w2' + B w2 = -omega T, w2 = -omega T / B (1 - exp(-B t / J)).
TEST(MechanicRotationalInertiaWithSingleGear, ReversedGearedSpinUp) {
    TlmHarness h;
    const double T = 4.0, U = 3.0, J = 0.2, B = 2.0, tau = J / B;
    h.add("MechanicTorqueTransformer", "Drive", {{"T#Value", T}});
    h.add("MechanicRotationalInertiaWithSingleGear", "G",
          {{"omega#Value", U}, {"B#Value", B}, {"J", J}});
    h.add("MechanicTorqueTransformer", "Free", {{"T#Value", 0.0}});
    h.connect("Drive", "P1", "G", "P1");
    h.connect("G", "P2", "Free", "P1");
    h.run(10.0 * tau, tau / 1000.0, 11);
    const double w2 = -U * T / B * (1.0 - std::exp(-10.0));
    EXPECT_REL_NEAR(h.last("G#P2#AngularVelocity"), w2, 1e-6);
    EXPECT_REL_NEAR(h.last("G#P1#AngularVelocity"), U * h.last("G#P2#AngularVelocity"), 1e-15);
    EXPECT_REL_NEAR(h.last("G#P1#Angle"), U * h.last("G#P2#Angle"), 1e-15);
}

// Torque ratio: T on P1 balances -omega T on P2 (no motion).
TEST(MechanicRotationalInertiaWithSingleGear, TorqueRatioBalances) {
    TlmHarness h;
    h.add("MechanicTorqueTransformer", "Drive", {{"T#Value", 5.0}});
    h.add("MechanicRotationalInertiaWithSingleGear", "G", {{"omega#Value", 2.0}});
    h.add("MechanicTorqueTransformer", "Load", {{"T#Value", -10.0}});
    h.connect("Drive", "P1", "G", "P1");
    h.connect("G", "P2", "Load", "P1");
    h.run(1.0, 1e-3);
    EXPECT_NEAR(h.last("G#P2#AngularVelocity"), 0.0, 1e-12);
}

// A geared shaft driven at w1 on Pmr1, an inertia with damping B on Pmr2. In steady state the
// gear holds w2 = -w1 / g (node sign convention, as a shaft's w2 = -w1), the torque ratio is
// T1 = T2 / g and the power passes unchanged: T1 w1 = -T2 w2 (lossless), with T2 = B |w2|.
TEST(MechanicGearShaft, SpeedTorqueAndPowerRatio) {
    const double w1 = 6.0, g = 3.0, B = 1.0;
    TlmHarness h;
    h.add("MechanicAngularVelocityTransformer", "Drive", {{"omega#Value", w1}});
    h.add("MechanicGearShaft", "G", {{"gearRatio#Value", g}, {"Ks#Value", 1000.0}});
    h.add("MechanicRotationalInertia", "J", {{"J", 0.1}, {"B#Value", B}});
    h.add("MechanicTorqueTransformer", "Free", {{"T#Value", 0.0}});
    h.connect("Drive", "out", "G", "Pmr1");
    h.connect("G", "Pmr2", "J", "P1");
    h.connect("J", "P2", "Free", "P1");
    h.run(10.0, 1e-4, 11);
    const double wa = h.last("G#Pmr1#AngularVelocity"), wb = h.last("G#Pmr2#AngularVelocity");
    const double Ta = h.last("G#Pmr1#Torque"), Tb = h.last("G#Pmr2#Torque");
    EXPECT_REL_NEAR(std::fabs(wa), w1, 1e-12);
    EXPECT_REL_NEAR(wb, -wa / g, 1e-6);
    EXPECT_REL_NEAR(std::fabs(Tb), B * w1 / g, 1e-6);
    EXPECT_REL_NEAR(Ta, Tb / g, 1e-6);
    EXPECT_REL_NEAR(Ta * wa, -Tb * wb, 1e-6);
}

// MechanicGear with a torque T on Pmr1 and a free Pmr2 (Bg = 0): Jg w2' = g T. The trapezoid
// starts from the start torque 0, so exactly w2[k] = g T (t[k] - dt/2) / Jg, and w1 = -g w2.
// The work done at Pmr1, the integral of -T1 w1, equals the kinetic energy Jg w2^2 / 2.
TEST(MechanicGear, AcceleratesInertiaAndConservesEnergy) {
    const double T = 3.0, g = 2.5, J = 0.5, dt = 1e-3;
    TlmHarness h;
    h.add("MechanicTorqueTransformer", "Drive", {{"T#Value", T}});
    h.add("MechanicGear", "G",
          {{"gearRatio#Value", g}, {"Jg#Value", J}, {"Bg#Value", 0.0}, {"myfric#Value", 0.0}});
    h.add("MechanicTorqueTransformer", "Free", {{"T#Value", 0.0}});
    h.connect("Drive", "P1", "G", "Pmr1");
    h.connect("G", "Pmr2", "Free", "P1");
    h.run(1.0, dt);
    const auto& t = h.time();
    const auto w1 = h.series("G#Pmr1#AngularVelocity"), w2 = h.series("G#Pmr2#AngularVelocity");
    const auto T1 = h.series("G#Pmr1#Torque"), a1 = h.series("G#Pmr1#Angle");
    const auto a2 = h.series("G#Pmr2#Angle");
    double work = 0.0;
    for (std::size_t k = 1; k < t.size(); ++k) {
        work += 0.5 * dt * (-T1[k] * w1[k] - T1[k - 1] * w1[k - 1]);
        if (k % 97 != 0) continue;
        EXPECT_REL_NEAR(w2[k] - w2[k - 1], g * T * dt / J, 1e-9);
        EXPECT_NEAR(w2[k], g * T * t[k] / J, g * T * dt / J);
        EXPECT_REL_NEAR(w1[k], -g * w2[k], 1e-12);
        EXPECT_REL_NEAR(a1[k], -g * a2[k], 1e-9);
        EXPECT_REL_NEAR(work, 0.5 * J * w2[k] * w2[k], 2.0 * dt / t[k]);
    }
    EXPECT_REL_NEAR(h.last("G#Pmr1#EquivalentInertia"), J / (g * g), 1e-15);
}

// Torque ratio: T on Pmr1 balances g T on Pmr2.
TEST(MechanicGear, TorqueRatioBalances) {
    TlmHarness h;
    h.add("MechanicTorqueTransformer", "Drive", {{"T#Value", 4.0}});
    h.add("MechanicGear", "G", {{"gearRatio#Value", 3.0}});
    h.add("MechanicTorqueTransformer", "Load", {{"T#Value", 12.0}});
    h.connect("Drive", "P1", "G", "Pmr1");
    h.connect("G", "Pmr2", "Load", "P1");
    h.run(1.0, 1e-3);
    EXPECT_NEAR(h.last("G#Pmr2#AngularVelocity"), 0.0, 1e-12);
}

namespace {
// A speed source through a torsional spring into the clutch; the output has damping Bg only.
void addClutchRig(TlmHarness& h, double omega, double g, double B, double tmax) {
    h.add("MechanicAngularVelocityTransformer", "Drive", {{"omega#Value", omega}});
    // A shaft with numerical damping (alpha): a lossless TLM spring keeps an odd-even
    // two-step oscillation of its waves between a speed source and the clutch.
    h.add("MechanicRotShaft", "S", {{"Ks#Value", 1000.0}, {"alpha#Value", 0.1}});
    h.add("MechanicGearClutch", "C",
          {{"gearRatio#Value", g}, {"tmax#Value", tmax}, {"Jg#Value", 0.1}, {"Bg#Value", B}});
    h.add("MechanicTorqueTransformer", "Free", {{"T#Value", 0.0}});
    h.connect("Drive", "out", "S", "Pmr1");
    h.connect("S", "Pmr2", "C", "Pmr1");
    h.connect("C", "Pmr2", "Free", "P1");
}
} // namespace

// Below tmax the clutch holds: the output turns at omega / g and carries Bg omega / g, so the
// input torque is T1 = Bg omega / g^2 (power Bg w2^2 = T1 omega).
TEST(MechanicGearClutch, HoldsBelowMaxTorque) {
    const double omega = 10.0, g = 2.0, B = 1.0;
    TlmHarness h;
    addClutchRig(h, omega, g, B, 500.0);
    h.run(5.0, 1e-4, 11);
    EXPECT_REL_NEAR(std::fabs(h.last("C#Pmr2#AngularVelocity")), omega / g, 1e-6);
    EXPECT_REL_NEAR(std::fabs(h.last("C#Pmr1#Torque")), B * omega / (g * g), 1e-6);
    EXPECT_REL_NEAR(h.last("C#Pmr1#AngularVelocity"), -g * h.last("C#Pmr2#AngularVelocity"), 1e-6);
}

// Above tmax it slips: the input torque is held at tmax, the output settles where Bg w2 = g tmax,
// and the input side keeps turning with the drive (|w1| = omega > g w2).
TEST(MechanicGearClutch, SlipsAtMaxTorque) {
    const double omega = 10.0, g = 2.0, B = 1.0, tmax = 1.0;
    TlmHarness h;
    addClutchRig(h, omega, g, B, tmax);
    h.run(5.0, 1e-4, 11);
    EXPECT_REL_NEAR(std::fabs(h.last("C#Pmr1#Torque")), tmax, 1e-9);
    EXPECT_REL_NEAR(std::fabs(h.last("C#Pmr2#AngularVelocity")), g * tmax / B, 1e-6);
    EXPECT_REL_NEAR(std::fabs(h.last("C#Pmr1#AngularVelocity")), omega, 1e-6);
}

// Rack and pinion: a rack force F on P1 spins a free pinion up to w2 = g F / B on the first-order
// curve (J w2' + B w2 = g F), the rack moves at v1 = -g w2; F balances the torque g F on P2.
TEST(MechanicRackAndPinion, ForceToTorque) {
    const double F = 20.0, g = 0.05, J = 0.01, B = 0.1, tau = J / B;
    TlmHarness h;
    h.add("MechanicForceTransformer", "F", {{"F#Value", F}});
    h.add("MechanicRackAndPinion", "R", {{"omega#Value", g}, {"J#Value", J}, {"B#Value", B}});
    h.add("MechanicTorqueTransformer", "Free", {{"T#Value", 0.0}});
    h.connect("F", "P1", "R", "P1");
    h.connect("R", "P2", "Free", "P1");
    h.run(10.0 * tau, tau / 1000.0, 11);
    EXPECT_REL_NEAR(h.last("R#P2#AngularVelocity"), g * F / B * (1.0 - std::exp(-10.0)), 1e-6);
    EXPECT_REL_NEAR(h.last("R#P1#Velocity"), -g * h.last("R#P2#AngularVelocity"), 1e-15);
    EXPECT_REL_NEAR(h.last("R#P1#Position"), -g * h.last("R#P2#Angle"), 1e-15);

    TlmHarness b;
    b.add("MechanicForceTransformer", "F", {{"F#Value", F}});
    b.add("MechanicRackAndPinion", "R", {{"omega#Value", g}});
    b.add("MechanicTorqueTransformer", "Load", {{"T#Value", g * F}});
    b.connect("F", "P1", "R", "P1");
    b.connect("R", "P2", "Load", "P1");
    b.run(1.0, 1e-3);
    EXPECT_NEAR(b.last("R#P2#AngularVelocity"), 0.0, 1e-12);
}

// Ball screw: the torque the screw needs is g0 F / ny when it drives the nut, the torque the nut
// produces is g0 ny2 F when the load drives the screw (g0 = L / 2 pi). With damping B the screw
// settles at w2 = (g F - T) / B with the g of the regime, and the nut follows v1 = -g0 w2.
TEST(MechanicBallScrew, ForwardAndReverseEfficiency) {
    const double L = 0.01, ny = 0.9, ny2 = 0.8, B = 10.0, T = 1.0,
                 g0 = L / (2.0 * 3.141592653589793);
    for (const double F : {100.0, 1000.0}) {
        const bool screwDrives = g0 / ny * F <= T;
        const double g = screwDrives ? g0 / ny : g0 * ny2;
        TlmHarness h;
        h.add("MechanicForceTransformer", "Load", {{"F#Value", F}});
        h.add("MechanicBallScrew", "S",
              {{"L#Value", L},
               {"ny#Value", ny},
               {"ny2#Value", ny2},
               {"J#Value", 0.01},
               {"B#Value", B}});
        h.add("MechanicTorqueTransformer", "Motor", {{"T#Value", T}});
        h.connect("Load", "P1", "S", "P1");
        h.connect("S", "P2", "Motor", "P1");
        h.run(0.1, 1e-5, 11);
        const double w2 = (g * F - T) / B;
        EXPECT_REL_NEAR(h.last("S#P2#AngularVelocity"), w2, 1e-6) << F;
        EXPECT_REL_NEAR(h.last("S#P1#Velocity"), -g0 * w2, 1e-6) << F;
        EXPECT_REL_NEAR(h.last("S#P1#Force"), F, 1e-12) << F;
    }
}

// Worm drive: a torque on P1 drives the output (J w2' + B w2 = omega T); a load torque on P2
// cannot drive it back (self-locking): nothing moves.
TEST(MechanicWormDrive, DrivesForwardAndLocksBackwards) {
    const double T = 2.0, U = 4.0, J = 0.1, B = 1.0, tau = J / B;
    TlmHarness h;
    h.add("MechanicTorqueTransformer", "Drive", {{"T#Value", T}});
    h.add("MechanicWormDrive", "W", {{"omega#Value", U}, {"B#Value", B}, {"J", J}});
    h.add("MechanicTorqueTransformer", "Free", {{"T#Value", 0.0}});
    h.connect("Drive", "P1", "W", "P1");
    h.connect("W", "P2", "Free", "P1");
    h.run(10.0 * tau, tau / 1000.0, 11);
    EXPECT_REL_NEAR(h.last("W#P2#AngularVelocity"), U * T / B * (1.0 - std::exp(-10.0)), 1e-6);
    EXPECT_REL_NEAR(h.last("W#P1#AngularVelocity"), -U * h.last("W#P2#AngularVelocity"), 1e-15);

    TlmHarness b;
    b.add("MechanicTorqueTransformer", "Drive", {{"T#Value", 0.0}});
    b.add("MechanicWormDrive", "W", {{"omega#Value", U}});
    // The load steps on after the start: Hopsan starts the filters' delayed input with the start
    // torques, unclipped, which would give the output a small kick backwards.
    b.add("SignalStep", "On", {{"y_0#Value", 0.0}, {"y_A#Value", 50.0}, {"t_step#Value", 0.01}});
    b.add("MechanicTorqueTransformer", "Load");
    b.connect("On", "out", "Load", "T");
    b.connect("Drive", "P1", "W", "P1");
    b.connect("W", "P2", "Load", "P1");
    b.run(1.0, 1e-3);
    EXPECT_EQ(b.last("W#P2#AngularVelocity"), 0.0);
    EXPECT_EQ(b.last("W#P1#Angle"), 0.0);
}
