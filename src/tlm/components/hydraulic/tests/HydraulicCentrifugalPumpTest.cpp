// The centrifugal pump at a given speed against Euler's pump curve and its power balance.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>
#include <numbers>

using koppla::testing::TlmHarness;

namespace {
constexpr double kW = 157.0, kD = 0.3, kKl = 0.1, kAp = 0.001, kRho = 870.0, kKcp = 1e-11;
constexpr double kBp = 0.1;

// The pump between an inlet and an outlet pressure source; radial blades (beta2 = pi/2: no slip
// term), so the ideal pressure rise is rho u^2 with u = omega d/2.
TlmHarness& pump(TlmHarness& h, double p1, double p2) {
    h.add("HydraulicPressureSourceC", "In", {{"p#Value", p1}});
    h.add("HydraulicPressureSourceC", "Out", {{"p#Value", p2}});
    h.add("HydraulicCentrifugalPump", "P", {{"beta2#Value", std::numbers::pi / 2.0}});
    h.connect("In", "P1", "P", "P1");
    h.connect("P", "P2", "Out", "P1");
    h.run(0.05, 1e-4, 11);
    return h;
}
} // namespace

// Along the pump curve the pressure rise plus the flow loss kl rho q^2/(2 Ap^2) is the ideal
// rise rho (omega d/2)^2: q = Ap sqrt(2 (rho (omega d/2)^2 - dp)/(kl rho)) plus the leakage
// Kcp (p1 - p2) (to the smoothing of the root, 1e-6 here).
TEST(HydraulicCentrifugalPump, PumpCurve) {
    const double shutOff = kRho * std::pow(kW * kD / 2.0, 2);
    for (const double dp : {0.0, 1e5, 2e5, 4e5}) {
        TlmHarness h;
        pump(h, 1e5, 1e5 + dp);
        const double q = kAp * std::sqrt(2.0 * (shutOff - dp) / (kKl * kRho)) - kKcp * dp;
        EXPECT_REL_NEAR(h.last("P#P2#Flow"), q, 1e-5) << dp;
        EXPECT_EQ(h.last("P#P1#Flow"), -h.last("P#P2#Flow"));
        EXPECT_REL_NEAR(h.last("P#Pout#Value"), dp * q, 1e-5) << dp;
    }
}

// The shaft power covers the viscous loss, the hydraulic power and the flow loss:
// T omega = Bp omega^2 + dp q + kl rho q^3/(2 Ap^2) (to Hopsan's regularisation of the speed
// by 0.001 rad/s and the leakage terms).
TEST(HydraulicCentrifugalPump, PowerBalance) {
    TlmHarness h;
    const double dp = 2e5;
    pump(h, 1e5, 1e5 + dp);
    const double q = h.last("P#P2#Flow");
    const double shaft = kBp * kW * kW + dp * q + kKl * kRho * q * q * q / (2.0 * kAp * kAp);
    EXPECT_REL_NEAR(h.last("P#Pin#Value"), shaft, 1e-4);
    EXPECT_REL_NEAR(h.last("P#torp#Value") * kW, shaft, 1e-4);
}

// The pump with its own shaft, driven by a constant torque T0 at Pmr1 (a C-type torque source):
// it spins up (at negative port speed, Hopsan's convention for this component) until the shaft
// power covers friction and the hydraulic power, T0 |w| = Bp w^2 + dp q + kl rho q^3/(2 Ap^2)
// (to the 0.001 rad/s regularisation), and the flow is on Euler's pump curve at that speed.
TEST(HydraulicCentrifugalPumpJ, SpinsUpToThePowerBalance) {
    TlmHarness h;
    const double dp = 2e5, T0 = 263.0;
    h.add("HydraulicPressureSourceC", "In", {{"p#Value", 1e5}});
    h.add("HydraulicPressureSourceC", "Out", {{"p#Value", 1e5 + dp}});
    h.add("HydraulicCentrifugalPumpJ", "P", {{"beta2#Value", std::numbers::pi / 2.0}});
    h.add("MechanicTorqueTransformer", "M", {{"T#Value", T0}});
    h.connect("In", "P1", "P", "P1");
    h.connect("P", "P2", "Out", "P1");
    h.connect("P", "Pmr1", "M", "P1");
    h.run(3.0, 1e-4, 31);
    const double w = -h.last("P#Pmr1#AngularVelocity");
    EXPECT_GT(w, 100.0);
    const double q = h.last("P#P2#Flow");
    const double curve =
        kAp * std::sqrt(2.0 * (kRho * std::pow(w * kD / 2.0, 2) - dp) / (kKl * kRho)) - kKcp * dp;
    EXPECT_REL_NEAR(q, curve, 1e-5);
    const double power = kBp * w * w + dp * q + kKl * kRho * q * q * q / (2.0 * kAp * kAp);
    EXPECT_REL_NEAR(h.last("P#Pin#Value"), power, 1e-4);
    EXPECT_REL_NEAR(T0 * w, power, 1e-4);
    EXPECT_REL_NEAR(h.last("P#Pout#Value"), dp * q, 1e-9);
}
