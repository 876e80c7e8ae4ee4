// The linear actuator with link against its steady speed (closed form) and its angle limit.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

using koppla::testing::TlmHarness;

namespace {
constexpr double kKe = 0.13, kRa = 0.04, kBm = 0.0012, kLa = 0.08;

// Source U between Pel1 and ground; the link against a torque source T_L; no dry friction.
TlmHarness& actuator(TlmHarness& h, double U, double TL, double g, double pitch) {
    h.add("ElectricUsource", "U", {{"uin#Value", U}});
    h.add("ElectricGround", "Gnd");
    h.add("ElectricMotorGearScrewLink", "M",
          {{"gearRatio#Value", g}, {"pitch#Value", pitch}, {"myg#Value", 0.0}, {"mys#Value", 0.0}});
    h.add("MechanicTorqueTransformer", "Load", {{"T#Value", TL}});
    h.connect("U", "Pel1", "M", "Pel1");
    h.connect("M", "Pel2", "Gnd", "Pel1");
    h.connect("M", "Pmr1", "Load", "P1");
    return h;
}
} // namespace

// Inside its angle range the link turns at the speed where g Ke i = T_L + g^2 (la^2/pitch^2 + Bm) w
// with Ra i = U - g Ke (la/pitch) w:
// w = (g Ke U/Ra - T_L)/(g^2 (la^2/pitch^2 + Bm) + g^2 Ke^2 la/(pitch Ra)); the motor turns at
// wm = g w; the port delivers T_L w.
TEST(ElectricMotorGearScrewLink, SteadySpeed) {
    TlmHarness h;
    const double U = 12.0, TL = 5.0, g = 2.0, pitch = 0.0008;
    actuator(h, U, TL, g, pitch).run(0.1, 1e-5, 11);
    const double r = kLa / pitch;
    const double w =
        (g * kKe * U / kRa - TL) / (g * g * (r * r + kBm) + g * g * kKe * kKe * r / kRa);
    EXPECT_REL_NEAR(h.last("M#Pmr1#AngularVelocity"), w, 1e-8);
    EXPECT_REL_NEAR(h.last("M#Pel2#Current"), (U - g * kKe * r * w) / kRa, 1e-8);
    EXPECT_REL_NEAR(h.last("M#wm#Value"), g * w, 1e-8);
    EXPECT_REL_NEAR(h.last("M#Pout#Value"), TL * w, 1e-8);
}

// Driven past thetamax the link stops there: theta = thetamax, the speed held at ~0 (Hopsan's
// 1e-9 derivative of the limit).
TEST(ElectricMotorGearScrewLink, AngleLimit) {
    TlmHarness h;
    actuator(h, 12.0, 0.0, 2.0, 0.08).run(0.3, 1e-5, 11);
    EXPECT_REL_NEAR(h.last("M#Pmr1#Angle"), 0.5, 1e-9);
    EXPECT_NEAR(h.last("M#Pmr1#AngularVelocity"), 0.0, 1e-6);
}
