// The DC motors against their closed forms: the first-order speed rise of a free shaft, the
// steady speed with friction, gearing and a load torque, and the power balance.
#include "TlmHarness.hpp"
#include "Tolerance.hpp"

#include <cmath>

using koppla::testing::TlmHarness;

namespace {
// Source U between Pel1 and ground at Pel2; the shaft against a torque source T_L (c = T_L, Zc =
// 0).
void motorCircuit(TlmHarness& h, double U, double TL) {
    h.add("ElectricUsource", "U", {{"uin#Value", U}});
    h.add("ElectricGround", "Gnd");
    h.add("MechanicTorqueTransformer", "Load", {{"T#Value", TL}});
    h.connect("U", "Pel1", "M", "Pel1");
    h.connect("M", "Pel2", "Gnd", "Pel1");
    h.connect("M", "Pmr1", "Load", "P1");
}
} // namespace

// Free shaft, no dry friction: Jm w' = Ke i - Bm w, Ra i = U - Ke w, so
// w = w_inf (1 - exp(-t/tau)), w_inf = Ke U/(Ke^2 + Ra Bm), tau = Jm Ra/(Ke^2 + Ra Bm).
// Electric power in = copper loss + mechanical power Ke i w.
TEST(ElectricMotor, FreeShaftSpeedRise) {
    TlmHarness h;
    const double U = 12.0, Ke = 0.13, Ra = 0.04, Bm = 0.0012, Jm = 0.05;
    h.add("ElectricMotor", "M", {{"Jm#Value", Jm}});
    motorCircuit(h, U, 0.0);
    const double winf = Ke * U / (Ke * Ke + Ra * Bm), tau = Jm * Ra / (Ke * Ke + Ra * Bm);
    h.run(5.0 * tau, tau / 2000.0, 51);
    const auto w = h.series("M#Pmr1#AngularVelocity");
    const auto pin = h.series("M#Pin#Value"), i = h.series("M#Pel2#Current");
    const auto& t = h.time();
    for (std::size_t k = 1; k < t.size(); ++k) {
        EXPECT_NEAR(w[k], winf * (1.0 - std::exp(-t[k] / tau)), 1e-3 * winf) << t[k];
        EXPECT_REL_NEAR(i[k], (U - Ke * w[k]) / Ra, 1e-6) << t[k];
        EXPECT_REL_NEAR(pin[k], Ra * i[k] * i[k] + Ke * i[k] * w[k], 1e-9) << t[k];
    }
    EXPECT_NEAR(h.last("M#Pout#Value"), 0.0, 1e-12); // no torque on the shaft
}

// With dry friction Tm0 (speed above wc) and a load torque T_L: at steady state
// Ke (U - Ke w)/Ra = Bm w + Tm0 + T_L.
TEST(ElectricMotor, SteadySpeedWithFrictionAndLoad) {
    TlmHarness h;
    const double U = 12.0, Ke = 0.13, Ra = 0.04, Bm = 0.0012, Tm0 = 0.5, TL = 3.0;
    h.add("ElectricMotor", "M", {{"Jm#Value", 0.01}, {"Tm0#Value", Tm0}});
    motorCircuit(h, U, TL);
    h.run(2.0, 1e-4, 11);
    const double w = (Ke * U / Ra - Tm0 - TL) / (Ke * Ke / Ra + Bm);
    EXPECT_REL_NEAR(h.last("M#Pmr1#AngularVelocity"), w, 1e-8);
    EXPECT_REL_NEAR(h.last("M#Pmr1#Torque"), TL, 1e-12);
    EXPECT_REL_NEAR(h.last("M#Pout#Value"), TL * w, 1e-8);
    EXPECT_REL_NEAR(h.last("M#tormg#Value"), TL, 1e-6); // the generated torque less friction
}

// Geared (ratio g = w_motor/w_load), with load friction BL, gear friction myfric |T| and a load
// torque: g Ke (U - g Ke w)/Ra = T_L + (BL + g^2 Bm) w + g Tm0 + myfric T_L at the load speed
// w; the motor turns at g w.
TEST(ElectricMotorGear, SteadySpeedThroughTheGear) {
    TlmHarness h;
    const double U = 24.0, g = 3.0, Ke = 0.13, Ra = 0.04, Bm = 0.0012, Tm0 = 0.2, BL = 0.05;
    const double fr = 0.02, TL = 6.0;
    h.add("ElectricMotorGear", "M",
          {{"gearRatio#Value", g},
           {"Tm0#Value", Tm0},
           {"BL#Value", BL},
           {"myfric#Value", fr},
           {"JL#Value", 0.1},
           {"Jm#Value", 0.01}});
    motorCircuit(h, U, TL);
    h.run(3.0, 1e-4, 11);
    const double w =
        (g * Ke * U / Ra - TL - g * Tm0 - fr * TL) / (g * g * Ke * Ke / Ra + BL + g * g * Bm);
    EXPECT_REL_NEAR(h.last("M#Pmr1#AngularVelocity"), w, 1e-8);
    EXPECT_REL_NEAR(h.last("M#wm#Value"), g * w, 1e-8);
    EXPECT_REL_NEAR(h.last("M#Pel2#Current"), (U - g * Ke * w) / Ra, 1e-8);
    EXPECT_REL_NEAR(h.last("M#Pout#Value"), TL * w, 1e-8);
}

// gearRatio = 1 without load inertia, load friction and gear friction is ElectricMotor.
TEST(ElectricMotorGear, UngearedIsTheMotor) {
    TlmHarness a, b;
    a.add("ElectricMotor", "M", {{"Jm#Value", 0.05}, {"Tm0#Value", 0.3}});
    motorCircuit(a, 12.0, 1.0);
    b.add("ElectricMotorGear", "M",
          {{"Jm#Value", 0.05},
           {"Tm0#Value", 0.3},
           {"JL#Value", 0.0},
           {"BL#Value", 0.0},
           {"myfric#Value", 0.0},
           {"gearRatio#Value", 1.0}});
    motorCircuit(b, 12.0, 1.0);
    a.run(0.5, 1e-4, 21);
    b.run(0.5, 1e-4, 21);
    const auto wa = a.series("M#Pmr1#AngularVelocity"), wb = b.series("M#Pmr1#AngularVelocity");
    for (std::size_t k = 0; k < wa.size(); ++k) EXPECT_REL_NEAR(wb[k], wa[k], 1e-12) << k;
}
